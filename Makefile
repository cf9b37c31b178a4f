# Thin wrapper for the README's two commands.
BUILD ?= build
JOBS  ?= $(shell nproc)

.PHONY: deps build demo test sanitize bench validate report clean

deps:
	@scripts/install-deps

build: deps
	@cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release $(CMAKE_ARGS) >/dev/null
	@cmake --build $(BUILD) -j $(JOBS)

# The demo: the impact of examples/demo.toml, then its pictures and energies in out/demo/.
DEMO_WINDOW = 0.008,0.032,-0.012,0.012
demo: build
	$(BUILD)/tessera run examples/demo.toml -o out/demo
	$(BUILD)/tessera render out/demo --time 3e-6 --field pressure --window $(DEMO_WINDOW) -o out/demo/pressure_3us.png
	$(BUILD)/tessera render out/demo --time 8e-6 --field von_mises --window $(DEMO_WINDOW) -o out/demo/von_mises_8us.png
	$(BUILD)/tessera render out/demo --time 8e-6 --field material --window $(DEMO_WINDOW) -o out/demo/material_8us.png
	/usr/bin/python3 scripts/plot.py energy out/demo/history.csv -o out/demo/energies.png

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# The unit-labelled tests under AddressSanitizer, LeakSanitizer and UndefinedBehaviorSanitizer:
# a separate build at -O1 with assertions on (about 5 min to build, 2 min to run on two cores).
SANITIZE_BUILD ?= build-sanitize
sanitize: deps
	@cmake -S . -B $(SANITIZE_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS=-O1 \
	  -DTESSERA_SANITIZE=ON -DTESSERA_BENCH=OFF $(CMAKE_ARGS) >/dev/null
	@cmake --build $(SANITIZE_BUILD) -j $(JOBS) --target tessera tessera_unit_tests tessera_fuzz_replay
	cd $(SANITIZE_BUILD) && ctest -L unit --output-on-failure -j $(JOBS)

bench: build
	$(BUILD)/tessera_bench

# The paper's three problems in full (about 30 min), then docs/validation.md from them. A
# script whose run fails still writes its section (the failure said in it), and the next goes on.
validate: build
	-validation/shell_collapse.py --run --report --tessera $(BUILD)/tessera
	-validation/lv_impact.py --run --report --tessera $(BUILD)/tessera
	-validation/hv_impact.py --run --report --resolutions 0.5 1.33 --tessera $(BUILD)/tessera
	validation/report.py

# docs/validation.md from the runs already in out/ (the scripts' --report without --run).
report:
	-validation/shell_collapse.py --report
	-validation/lv_impact.py --report
	-validation/hv_impact.py --report --resolutions 0.5 1.33
	validation/report.py

clean:
	rm -rf $(BUILD) $(SANITIZE_BUILD) out
