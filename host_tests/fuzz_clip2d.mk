# 2D clipper fuzzing (libFuzzer, Debian clang: scripts/deps).
#   make fuzz-clip2d [FUZZ_SECONDS=60]   the 2D clippers under ASan+UBSan
#   make fuzz-clip2d-short               20 s, part of `make test`
# fuzz/fuzz_clip2d.c checks every result against a double evaluation:
# EBADINPUT for out-of-range input, the Cohen-Sutherland step bound, clipped
# ends inside the region and on the segment within 2 LSB, Sutherland-Hodgman
# vertices inside within 0.71 LSB per pass, Weiler-Atherton pieces inside.
# Seeds: fuzz/corpus/clip2d (binary,
# written by fuzz/corpus/make_seeds.py); new inputs go to
# $(BUILD)/fuzz/clip2d-corpus (not in git), crash files to $(BUILD)/fuzz/clip2d-.
# Any finding fails the target; each one becomes a case in
# host_tests/stability/ (regression).
FUZZ_CC      ?= clang
FUZZ_SECONDS ?= 60
FUZZ_CLIP2D_BIN := $(BUILD)/fuzz/fuzz_clip2d

$(FUZZ_CLIP2D_BIN): fuzz/fuzz_clip2d.c $(CORE_SRC) $(CORE_HDR) $(wildcard core/src/*.h)
	@mkdir -p $(@D)
	$(FUZZ_CC) -std=c99 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
	    -Icore/include $(CORE_DEFS) fuzz/fuzz_clip2d.c $(CORE_SRC) -lm -o $@

.PHONY: fuzz-clip2d fuzz-clip2d-short
fuzz-clip2d: $(FUZZ_CLIP2D_BIN)
	@mkdir -p $(BUILD)/fuzz/clip2d-corpus
	$(FUZZ_CLIP2D_BIN) -max_total_time=$(FUZZ_SECONDS) -max_len=256 -timeout=10 -rss_limit_mb=1024 \
	    -artifact_prefix=$(BUILD)/fuzz/clip2d- -print_final_stats=1 \
	    $(BUILD)/fuzz/clip2d-corpus fuzz/corpus/clip2d 2>&1 | \
	    grep -E '^(#[0-9]+ +DONE|INFO: seed|stat::number_of_executed_units|stat::peak_rss|==[0-9]+==|SUMMARY|artifact_prefix|Test unit written)' ; \
	    test $${PIPESTATUS[0]} -eq 0 && echo "fuzz-clip2d: $(FUZZ_SECONDS) s, no finding"

fuzz-clip2d-short:
	@$(MAKE) --no-print-directory fuzz-clip2d FUZZ_SECONDS=20

TEST_TARGETS += fuzz-clip2d-short
