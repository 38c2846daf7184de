# Texture fuzzing (libFuzzer, Debian clang: scripts/deps): the hosted
# texture loader on random images, then the textured triangle path
# (fuzz/fuzz_texture.c lists the checks).
#   make fuzz-texture [FUZZ_SECONDS=60]   under ASan+UBSan
#   make fuzz-texture-short               20 s, part of `make test`
# Seeds: fuzz/corpus/texture (binary, written by
# fuzz/corpus/make_texture_seeds.py); new inputs go to
# $(BUILD)/fuzz/texture-corpus (not in git), crash files to
# $(BUILD)/fuzz/texture-.  Any finding fails the target.
FUZZ_CC      ?= clang
FUZZ_SECONDS ?= 60
FUZZ_TEXTURE_BIN := $(BUILD)/fuzz/fuzz_texture

$(FUZZ_TEXTURE_BIN): fuzz/fuzz_texture.c ports/hosted/texture_host.c $(CORE_SRC) $(CORE_HDR) $(wildcard core/src/*.h ports/hosted/*.h)
	@mkdir -p $(@D)
	$(FUZZ_CC) -std=c11 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
	    -Icore/include -Iports/hosted $(CORE_DEFS) fuzz/fuzz_texture.c ports/hosted/texture_host.c $(CORE_SRC) -o $@

.PHONY: fuzz-texture fuzz-texture-short
fuzz-texture: $(FUZZ_TEXTURE_BIN)
	@mkdir -p $(BUILD)/fuzz/texture-corpus
	$(FUZZ_TEXTURE_BIN) -max_total_time=$(FUZZ_SECONDS) -max_len=1024 -timeout=10 -rss_limit_mb=1024 \
	    -artifact_prefix=$(BUILD)/fuzz/texture- -print_final_stats=1 \
	    $(BUILD)/fuzz/texture-corpus fuzz/corpus/texture 2>&1 | \
	    grep -E '^(#[0-9]+ +DONE|INFO: seed|stat::number_of_executed_units|stat::peak_rss|==[0-9]+==|SUMMARY|artifact_prefix|Test unit written|fuzz_texture:)' ; \
	    test $${PIPESTATUS[0]} -eq 0 && echo "fuzz-texture: $(FUZZ_SECONDS) s, no finding"

fuzz-texture-short:
	@$(MAKE) --no-print-directory fuzz-texture FUZZ_SECONDS=20

TEST_TARGETS += fuzz-texture-short
