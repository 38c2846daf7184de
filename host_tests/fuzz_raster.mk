# Triangle-path fuzzing (libFuzzer, Debian clang: scripts/deps).
#   make fuzz-raster [FUZZ_SECONDS=60]   homogeneous clip + project + raster under ASan+UBSan
#   make fuzz-raster-short               20 s, part of `make test`
# fuzz/fuzz_raster.c checks no write outside the band (canaries + ASan),
# the clipper's postcondition, exact coverage against an integer reference,
# varyings inside the vertex range.  Seeds: fuzz/corpus/raster (binary,
# written by fuzz/corpus/make_seeds.py); new inputs go to
# $(BUILD)/fuzz/raster-corpus (not in git), crash files to $(BUILD)/fuzz/raster-.
# Any finding fails the target; each one becomes a case in
# host_tests/stability/ (regression).
FUZZ_CC      ?= clang
FUZZ_SECONDS ?= 60
FUZZ_RASTER_BIN := $(BUILD)/fuzz/fuzz_raster

$(FUZZ_RASTER_BIN): fuzz/fuzz_raster.c $(CORE_SRC) $(CORE_HDR) $(wildcard core/src/*.h)
	@mkdir -p $(@D)
	$(FUZZ_CC) -std=c99 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
	    -Icore/include $(CORE_DEFS) fuzz/fuzz_raster.c $(CORE_SRC) -o $@

.PHONY: fuzz-raster fuzz-raster-short
fuzz-raster: $(FUZZ_RASTER_BIN)
	@mkdir -p $(BUILD)/fuzz/raster-corpus
	$(FUZZ_RASTER_BIN) -max_total_time=$(FUZZ_SECONDS) -max_len=512 -timeout=10 -rss_limit_mb=1024 \
	    -artifact_prefix=$(BUILD)/fuzz/raster- -print_final_stats=1 \
	    $(BUILD)/fuzz/raster-corpus fuzz/corpus/raster 2>&1 | \
	    grep -E '^(#[0-9]+ +DONE|INFO: seed|stat::number_of_executed_units|stat::peak_rss|==[0-9]+==|SUMMARY|artifact_prefix|Test unit written)' ; \
	    test $${PIPESTATUS[0]} -eq 0 && echo "fuzz-raster: $(FUZZ_SECONDS) s, no finding"

fuzz-raster-short:
	@$(MAKE) --no-print-directory fuzz-raster FUZZ_SECONDS=20

TEST_TARGETS += fuzz-raster-short
