# libFuzzer target for the scene parser (clang 14, ASan + UBSan).
#   make fuzz-scene FUZZ_SECONDS=600     a long run
#   fuzz-scene-short (~20 s) runs in `make test`
# Seeds: host_tests/fuzz/corpus/scene/ (+ examples/*.scene); new inputs go
# to build/fuzz-scene-corpus/, crashes to build/fuzz-scene-artifacts/.

FUZZ_CC      ?= clang
FUZZ_SECONDS ?= 60
FUZZ_SCENE_SRC := host_tests/fuzz/fuzz_scene.c ports/hosted/scene.c ports/hosted/shapes_host.c

$(BUILD)/fuzz-scene: $(FUZZ_SCENE_SRC) ports/hosted/scene.h
	@mkdir -p $(@D)
	$(FUZZ_CC) -std=c11 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
	    -Iports/hosted -Icore/include $(FUZZ_SCENE_SRC) -lm -o $@

# run-fuzz-scene SECONDS
define run-fuzz-scene
	@mkdir -p $(BUILD)/fuzz-scene-corpus $(BUILD)/fuzz-scene-seeds $(BUILD)/fuzz-scene-artifacts
	@cp host_tests/fuzz/corpus/scene/* $(wildcard examples/*.scene) $(BUILD)/fuzz-scene-seeds/
	$(BUILD)/fuzz-scene -max_total_time=$(1) -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
	    -dict=host_tests/fuzz/scene.dict -print_final_stats=1 \
	    -artifact_prefix=$(BUILD)/fuzz-scene-artifacts/ \
	    $(BUILD)/fuzz-scene-corpus $(BUILD)/fuzz-scene-seeds 2>&1 | \
	    grep -E '^(#[0-9]+ *DONE|stat::number_of_executed_units|stat::peak_rss|==[0-9]+==ERROR|SUMMARY|INFO: seed corpus)' ; \
	    test $${PIPESTATUS[0]} -eq 0 && echo "fuzz-scene: $(1) s, no finding"
endef

fuzz-scene: $(BUILD)/fuzz-scene
	$(call run-fuzz-scene,$(FUZZ_SECONDS))

fuzz-scene-short: $(BUILD)/fuzz-scene
	$(call run-fuzz-scene,20)

.PHONY: fuzz-scene fuzz-scene-short
TEST_TARGETS += fuzz-scene-short
