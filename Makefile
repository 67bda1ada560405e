# Edi: the two commands a fresh Debian 12 machine needs are `make demo` and `make test`.
# Each target does its own setup: `deps` installs only the Debian packages that are missing.

BUILD    ?= build
JOBS     ?= $(shell nproc)
WERROR   ?= $(if $(CI),ON,OFF)
EDI      := $(BUILD)/edi

DEBIAN_PACKAGES := cmake ninja-build g++ pkg-config \
  libbox2d-dev libeigen3-dev nlohmann-json3-dev libvalijson-dev libcli11-dev \
  libosmesa6-dev libpng-dev libdeflate-dev libfreetype-dev fonts-dejavu-core \
  catch2 libbenchmark-dev libfuzzylite-dev libenki-dev python3-dev pybind11-dev python3-numpy ffmpeg

# What only the tests need: the browser that plays episode.html, and what drives it.
TEST_PACKAGES := chromium python3-websocket python3-pil

# Debian's python3, which python3-dev's headers and the module in build/python are for.
PYTHON   ?= /usr/bin/python3

SUDO := $(shell [ "$$(id -u)" -eq 0 ] || echo sudo)

.PHONY: all deps test-deps configure build test demo bench levels pictures golden format test-asan fuzz soak suite clean

all: build

# Installs, as root, those of the Debian packages given that are missing.
define install_missing
	@missing=""; \
	for p in $(1); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "deps: installing$$missing"; \
	  $(SUDO) apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq --no-install-recommends $$missing; \
	else echo "deps: all Debian packages present"; fi
endef

deps:
	$(call install_missing,$(DEBIAN_PACKAGES))

test-deps: deps
	$(call install_missing,$(TEST_PACKAGES))

# Re-running cmake on a configured tree takes a second and picks up WERROR changes.
configure: deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release -DEDI_WERROR=$(WERROR) > $(BUILD).configure.log 2>&1 \
	  || { cat $(BUILD).configure.log; exit 1; }

build: configure
	cmake --build $(BUILD) -j $(JOBS)

test: build test-deps
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS) --timeout 600

# Regenerates tests/data/golden_hashes.tsv, the state hash of every shipped level's
# episodes for seeds 1-3, after a deliberate change of behavior: its diff shows the change
# in review (the ctest `golden:` compares against it).
golden: build
	EDI_GOLDEN_WRITE=$(CURDIR)/tests/data/golden_hashes.tsv $(BUILD)/tests/edi_tests "[golden]"
	@git --no-pager diff --stat -- tests/data/golden_hashes.tsv 2>/dev/null || true

# clang-format (.clang-format) over every C++ file of the tree.
FORMAT_PACKAGES := clang-format
format:
	$(call install_missing,$(FORMAT_PACKAGES))
	git ls-files '*.cpp' '*.hpp' | xargs clang-format -i

# The main job: record the coffee-fetch episode. A failed level (exit 1) still leaves its
# recording in out/; only bad input (exit 2) or a crash fails the demo.
demo: build
	@mkdir -p out
	$(EDI) run levels/coffee_run.json --record out/coffee_run --video; rc=$$?; \
	if [ $$rc -gt 1 ]; then exit $$rc; fi; \
	for f in summary.png episode.json episode.html episode.mp4; do \
	  [ -s out/coffee_run/$$f ] || { echo "demo: out/coffee_run/$$f was not written"; exit 1; }; done; \
	echo "demo: out/coffee_run/episode.html (the player: open it in a browser), out/coffee_run/episode.mp4,"; \
	echo "      out/coffee_run/summary.png (the run at a glance), out/coffee_run/frames/ (1280x720, 5 a second),"; \
	echo "      out/coffee_run/episode.json (checks, events, metrics)"

# Medians of 5 repetitions; the last lines print Edi's speed-up over fuzzylite. Then the
# scaling curves (whole runs), as a table and the README's plot; then Edi and Enki side by
# side (steps per second, 1, 10, 100 and 1000 robots).
bench: build
	$(BUILD)/tests/edi_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
	$(BUILD)/tests/edi_scale assets/readme/scale.png
	$(BUILD)/tests/edi_vs_enki --robots 1,10,100,1000 --seconds 600
	PYTHONPATH=$(BUILD)/python $(PYTHON) tests/bench/env_step_bench.py

# The mind on floors no one tuned it on: generated floors (train seeds 1-300, held out
# 10001-10300) and every shipped level mirrored and turned; build/suite/report.md. About
# four minutes on 2 cores; resumes where it stopped.
suite: build
	$(PYTHON) tests/suite/suite.py --edi $(EDI) --out $(BUILD)/suite --jobs $(JOBS)

# A two-hour simulated wander with people (real-time factor, RSS, NaN) and 1,000 episode
# resets in one process (RSS): about a minute; exits 1 if a target is missed.
soak: build
	$(BUILD)/tests/edi_soak

# The levels that pass today, over seeds 1..10 (longer than CI; run it before closing an
# issue). Levels join the list as the issues that make them pass land.
PASSING_LEVELS := levels/empty_room.json levels/corridor_follow.json levels/wander.json levels/door_offset.json levels/room5.json levels/closed_door.json \
  levels/localize_door.json levels/wet_corridor.json levels/localize_ignorance.json
levels: build
	$(EDI) batch $(PASSING_LEVELS) --seeds 1..10 --jobs $(JOBS) --out $(BUILD)/levels.jsonl

# The pictures in the README, 1280x720: a frame and the summary of door_offset (Fig. 8, the floor camera), the
# summary of room5 (Fig. 10), the summary of coffee_run as drawn, seed 2, and a frame of it through the follow
# camera at 120 s, as the closed door comes into view.
pictures: build
	$(EDI) run levels/door_offset.json --record $(BUILD)/pictures --quiet
	mkdir -p assets/readme
	cp $(BUILD)/pictures/frames/frame_00100.png assets/readme/door_offset_frame.png
	cp $(BUILD)/pictures/summary.png assets/readme/door_offset_summary.png
	$(EDI) run levels/room5.json --record $(BUILD)/pictures-room5 --quiet
	cp $(BUILD)/pictures-room5/summary.png assets/readme/room5_summary.png
	$(EDI) run levels/coffee_run.json --as-drawn --seed 2 --record $(BUILD)/pictures-coffee --fps 1 --quiet; [ $$? -le 1 ]
	cp $(BUILD)/pictures-coffee/summary.png assets/readme/coffee_run_summary.png
	cp $(BUILD)/pictures-coffee/frames/frame_00120.png assets/readme/coffee_run_follow_frame.png

# The test suite built with AddressSanitizer and UBSan (leaks inside OSMesa suppressed:
# tests/lsan.supp). About 8 minutes from a clean tree on 2 cores; CI runs it after make test.
# Without the Python module: one built with ASan cannot load into an uninstrumented python3.
test-asan: test-deps
	cmake -S . -B $(BUILD)-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DEDI_SANITIZE=ON -DEDI_BENCH=OFF -DEDI_PYTHON=OFF -DEDI_WERROR=$(WERROR) > $(BUILD)-asan.configure.log 2>&1 \
	  || { cat $(BUILD)-asan.configure.log; exit 1; }
	cmake --build $(BUILD)-asan -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp:print_suppressions=0 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --test-dir $(BUILD)-asan --output-on-failure -j $(JOBS) --timeout 3600

# libFuzzer (clang, ASan, UBSan) on the level loader and the rule parser, FUZZ_SECONDS each,
# from the shipped levels, plans and rule files and the bad-input corpora. A crash leaves
# its input in $(BUILD)-fuzz/ (crash-*, timeout-*): add it to the corpus once fixed.
FUZZ_PACKAGES := clang libclang-rt-14-dev
FUZZ_SECONDS ?= 60
fuzz: deps
	$(call install_missing,$(FUZZ_PACKAGES))
	cmake -S . -B $(BUILD)-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DEDI_FUZZ=ON -DEDI_TESTS=OFF -DEDI_BENCH=OFF \
	  > $(BUILD)-fuzz.configure.log 2>&1 || { cat $(BUILD)-fuzz.configure.log; exit 1; }
	cmake --build $(BUILD)-fuzz -j $(JOBS) --target edi_fuzz_level edi_fuzz_rules
	mkdir -p $(BUILD)-fuzz/corpus/level $(BUILD)-fuzz/corpus/rules
	$(BUILD)-fuzz/edi_fuzz_level -max_total_time=$(FUZZ_SECONDS) -timeout=10 -max_len=262144 -print_final_stats=1 \
	  -artifact_prefix=$(BUILD)-fuzz/ $(BUILD)-fuzz/corpus/level levels tests/data/bad_levels
	$(BUILD)-fuzz/edi_fuzz_rules -max_total_time=$(FUZZ_SECONDS) -timeout=10 -max_len=65536 -print_final_stats=1 \
	  -artifact_prefix=$(BUILD)-fuzz/ $(BUILD)-fuzz/corpus/rules behaviors/rules levels tests/data/bad_plans tests/data/rules

clean:
	rm -rf $(BUILD) $(BUILD)-asan $(BUILD)-fuzz out
