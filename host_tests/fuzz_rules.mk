# The one pattern of every libFuzzer target (included by host_tests/fuzz_*.mk).
#
#   $(eval $(call fuzz_target,NAME,SOURCES,FLAGS,MAX_LEN,SEEDS,DICT,RSS_MB))
#
# defines, for NAME (e.g. ply):
#   $(BUILD)/fuzz/fuzz_NAME   clang -fsanitize=fuzzer,address,undefined of
#                             SOURCES with FLAGS (includes, -std=...)
#   make fuzz-NAME            FUZZ_SECONDS (default 60) of fuzzing
#   make fuzz-NAME-short      FUZZ_SHORT_SECONDS (20), part of `make test`
# SEEDS: files copied into $(BUILD)/fuzz/NAME-seeds/ before each run (the
# committed corpus; libFuzzer reads it, never writes it); new inputs go to
# $(BUILD)/fuzz/NAME-corpus/ (not in git), crash files to
# $(BUILD)/fuzz/NAME-crash-*, leak/timeout files alike.  DICT: a libFuzzer
# dictionary or empty.  Any finding fails the target; each one becomes a
# regression case (host_tests/stability/regress/, or the target's seeds).
ifndef FUZZ_RULES_INCLUDED
FUZZ_RULES_INCLUDED := 1
FUZZ_CC            ?= clang
FUZZ_SECONDS       ?= 60
FUZZ_SHORT_SECONDS ?= 20
FUZZ_SAN := -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
# What a fuzz binary may include: it compiles its sources in one command,
# so the headers are listed rather than found by -MMD.
FUZZ_HDRS = $(CORE_HDR) $(wildcard core/src/*.h ports/hosted/*.h fuzz/*.h host_tests/fuzz/*.h)
# libFuzzer's status lines worth keeping in the log
FUZZ_KEEP := '^(\#[0-9]+[[:space:]]+DONE|INFO: seed|stat::number_of_executed_units|stat::peak_rss|==[0-9]+==|SUMMARY|artifact_prefix|Test unit written)'

define fuzz_target
FUZZ_BIN_$(1) := $$(BUILD)/fuzz/fuzz_$(1)
$$(FUZZ_BIN_$(1)): $(2) $$(FUZZ_HDRS)
	@mkdir -p $$(@D)
	$$(FUZZ_CC) $$(FUZZ_SAN) $(3) $$(CORE_DEFS) $(2) -lm -o $$@

.PHONY: fuzz-$(1) fuzz-$(1)-short
fuzz-$(1): $$(FUZZ_BIN_$(1))
	@rm -rf $$(BUILD)/fuzz/$(1)-seeds; mkdir -p $$(BUILD)/fuzz/$(1)-corpus $$(BUILD)/fuzz/$(1)-seeds
	@cp $(5) $$(BUILD)/fuzz/$(1)-seeds/
	$$(FUZZ_BIN_$(1)) -max_total_time=$$(FUZZ_SECONDS) -max_len=$(4) -timeout=10 -rss_limit_mb=$(or $(7),1024) \
	    $(if $(6),-dict=$(6)) -artifact_prefix=$$(BUILD)/fuzz/$(1)- -print_final_stats=1 \
	    $$(BUILD)/fuzz/$(1)-corpus $$(BUILD)/fuzz/$(1)-seeds 2>&1 | grep -E $$(FUZZ_KEEP); \
	    test $$$${PIPESTATUS[0]} -eq 0 && echo "fuzz-$(1): $$(FUZZ_SECONDS) s, no finding"

fuzz-$(1)-short:
	@$$(MAKE) --no-print-directory fuzz-$(1) FUZZ_SECONDS=$$(FUZZ_SHORT_SECONDS)

TEST_TARGETS  += fuzz-$(1)-short
TEST_PREBUILD += $$(FUZZ_BIN_$(1))
endef
endif
