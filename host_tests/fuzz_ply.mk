# PLY fuzzing (libFuzzer, Debian clang + libclang-rt-dev: scripts/deps).
#   make fuzz-ply [FUZZ_SECONDS=60]   fuzz the reader + triangulator under ASan+UBSan
#   make fuzz-ply-short               20 s, part of `make test`
# Seeds: the PLY test set (host_tests/data/ply) and hand-made edge cases
# (fuzz/corpus/ply); new inputs go to $(BUILD)/fuzz/ply-corpus (not in git),
# crash files to $(BUILD)/fuzz/.  Any finding fails the target.
FUZZ_CC      ?= clang
FUZZ_SECONDS ?= 60
FUZZ_PLY_BIN := $(BUILD)/fuzz/fuzz_ply

$(FUZZ_PLY_BIN): fuzz/fuzz_ply.c $(CORE_SRC) $(CORE_HDR)
	@mkdir -p $(@D)
	$(FUZZ_CC) -std=c99 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
	    -Icore/include $(CORE_DEFS) fuzz/fuzz_ply.c $(CORE_SRC) -o $@

.PHONY: fuzz-ply fuzz-ply-short
fuzz-ply: $(FUZZ_PLY_BIN)
	@mkdir -p $(BUILD)/fuzz/ply-corpus
	$(FUZZ_PLY_BIN) -max_total_time=$(FUZZ_SECONDS) -max_len=16384 -timeout=10 -rss_limit_mb=1024 \
	    -dict=fuzz/ply.dict -artifact_prefix=$(BUILD)/fuzz/ -print_final_stats=1 \
	    $(BUILD)/fuzz/ply-corpus fuzz/corpus/ply host_tests/data/ply 2>&1 | \
	    grep -E '^(#[0-9]+[[:space:]]+DONE|INFO: seed|stat::number_of_executed_units|stat::peak_rss|==[0-9]+==|SUMMARY|artifact_prefix|Test unit written)' ; \
	    exit $${PIPESTATUS[0]}

fuzz-ply-short:
	@$(MAKE) --no-print-directory fuzz-ply FUZZ_SECONDS=20

TEST_TARGETS += fuzz-ply-short
