# cgspec: the entry point for people and CI (`make help` lists every target). `make test` on a
# fresh Debian machine installs what is missing (apt packages, a venv with pinned pip packages,
# cargo crates, the npm packages of the report test), builds the three reference
# implementations, runs their native tests, validates the vectors, tests the runner, the
# grader and the HTML report, and runs the conformance matrix. Every step is idempotent and
# quick when done.

SHELL      := /bin/bash
.SHELLFLAGS := -eu -o pipefail -c
VENV       := .venv
PY         := $(VENV)/bin/python
CGSPEC     := $(VENV)/bin/cgspec
STAMP      := $(VENV)/.installed
CPP_BUILD  := build/cpp
CARGO      ?= cargo
RUST_MANIFEST := impl-rust/Cargo.toml
# The C++ build and its tests; netpbm's programs write some of the PPM vectors (vectors-check).
APT_PACKAGES := cmake ninja-build g++ nlohmann-json3-dev libgtest-dev netpbm
SUDO       := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
IMPLS      := --impl python --impl cpp --impl rust

.PHONY: help setup apt-deps venv build build-cpp build-rust test test-python test-cpp test-rust \
        test-runner test-properties validate conformance vectors vectors-check fuzz fuzz-ci clean test-fma

# $(call apt_install,PACKAGE[:COMMAND] ...): apt-get install the packages that are missing, with
# one `apt-get update` and only when something is missing. A package is there if dpkg has it
# or, given as PACKAGE:COMMAND, if COMMAND is on the PATH (a JDK or node from elsewhere).
define apt_install
	@missing=$$(for spec in $(1); do p=$${spec%%:*}; c=$${spec#*:}; \
	  { [ "$$c" != "$$spec" ] && command -v $$c >/dev/null; } || dpkg -s $$p >/dev/null 2>&1 || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "installing apt packages:" $$missing; \
	  $(SUDO) apt-get update -qq && $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing; \
	fi
endef

help: ## this list: every target and what it does
	@grep -hE '^[a-z][a-z0-9_-]*:.*## ' $(MAKEFILE_LIST) | \
	  sed -E 's/^([^:]+):.*## (.*)$$/\1\t\2/' | awk -F'\t' '{ printf "  make %-15s %s\n", $$1, $$2 }'

# --- setup ----------------------------------------------------------------------------
apt-deps: ## install the apt packages of the C++ build and netpbm (checks that cargo is there)
	$(call apt_install,$(APT_PACKAGES))
	@command -v $(CARGO) >/dev/null || { echo "cargo not found: install Rust (rustup) first"; exit 1; }

# The venv, rebuilt when a requirements or package file changes.
$(STAMP): requirements.txt runner/pyproject.toml impl-python/pyproject.toml
	python3 -m venv $(VENV)
	$(VENV)/bin/pip install -q --disable-pip-version-check -r requirements.txt
	$(VENV)/bin/pip install -q --disable-pip-version-check --no-deps -e runner -e impl-python
	touch $@

venv: $(STAMP) ## the .venv: pinned requirements.txt, runner and impl-python installed editable

setup: apt-deps venv ## apt packages and the venv

# --- build ----------------------------------------------------------------------------
build: build-cpp build-rust ## build the C++ and Rust references (release)

$(CPP_BUILD)/build.ninja: impl-cpp/CMakeLists.txt | apt-deps
	cmake -S impl-cpp -B $(CPP_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release

build-cpp: apt-deps $(CPP_BUILD)/build.ninja ## CMake + Ninja build of impl-cpp in build/cpp
	cmake --build $(CPP_BUILD) -j2

build-rust: apt-deps ## cargo build --release of impl-rust
	$(CARGO) build --release --quiet --manifest-path $(RUST_MANIFEST)

# --- tests ----------------------------------------------------------------------------
test: test-python test-cpp test-rust validate vectors-check test-runner conformance test-fma test-properties fuzz-ci test-grade test-report grade-attacks test-gallery test-report-drawings test-cpp-package test-rust-crate test-site ## what CI runs: every test below, installing what is missing

test-python: venv ## pytest of impl-python (unit tests and every vector in-process)
	$(PY) -m pytest -q impl-python/tests

test-cpp: build-cpp ## GoogleTest of impl-cpp through ctest (every vector in-process)
	ctest --test-dir $(CPP_BUILD) --output-on-failure -j2

test-rust: build-rust ## cargo test of impl-rust (every vector in-process)
	$(CARGO) test --release --quiet --manifest-path $(RUST_MANIFEST)

validate: venv ## cgspec validate: every vector file against the schemas and the op catalogue
	$(CGSPEC) validate

test-runner: venv ## pytest of the runner (oracles, generators, runner, formats; properties and the grading suite have their own targets)
	$(PY) -m pytest -q runner/tests --ignore=runner/tests/properties --ignore=runner/tests/grade

test-properties: venv build ## invariants through the protocol, bounded profile (batched: 16 inputs per round trip)
	CGSPEC_PROFILE=ci $(PY) -m pytest -q runner/tests/properties

fuzz-ci: venv build ## a short differential fuzzing run across the built references
	$(CGSPEC) fuzz $(IMPLS) --profile ci

fuzz: venv build ## the long profile: properties and differential fuzzing (over an hour)
	CGSPEC_PROFILE=long $(PY) -m pytest -q runner/tests/properties
	$(CGSPEC) fuzz $(IMPLS) --profile long

conformance: venv build ## build the three references, run every vector on each, print the matrix
	$(CGSPEC) run $(IMPLS) --quiet --max-failures 10 --max-failures-per-op 3

# --- the tolerant level against an honest port (spec/numerics.md#levels) ----------------
# The C++ reference built with fused multiply-add contraction on (-ffp-contract=fast -mfma
# -mavx2, and -march=x86-64-v3 where the CPU has every v3 feature): a port that differs from
# the references only by rounding. It must pass every vector at tolerant and fail strict on
# some (else the build did not contract, and the check proves nothing).
FMA_BUILD := build/cpp-fma
X86_V3    := avx avx2 bmi1 bmi2 f16c fma abm movbe xsave

test-fma: venv apt-deps ## C++ built with FMA contraction: passes every vector at tolerant, fails strict on some
	@if ! grep -qw fma /proc/cpuinfo || ! grep -qw avx2 /proc/cpuinfo; then \
	  echo "test-fma: SKIPPED: this CPU has no FMA/AVX2, so a contracted build cannot run here"; exit 0; fi; \
	march=x86-64-v3; for f in $(X86_V3); do grep -qw $$f /proc/cpuinfo || march=; done; \
	cmake -S impl-cpp -B $(FMA_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release -DCGREF_FMA=ON \
	  -DCGREF_FMA_MARCH="$$march" >/dev/null; \
	cmake --build $(FMA_BUILD) -j2 --target cgref-driver >/dev/null; \
	$(CGSPEC) run --impl "fma=$(FMA_BUILD)/cgref-driver" --level strict --quiet --format json \
	  --output $(FMA_BUILD)/strict.json || [ $$? = 1 ]; \
	fails=$$($(PY) -c 'import json,sys; print(sum(r["outcome"] != "pass" for r in json.load(open(sys.argv[1]))["records"]))' $(FMA_BUILD)/strict.json); \
	echo "test-fma: -march=$${march:-default} build: $$fails vectors differ at strict (expected: the bits differ)"; \
	[ "$$fails" -gt 0 ] || { echo "test-fma: the FMA build passes strict: it did not contract, so this proves nothing"; exit 1; }; \
	$(CGSPEC) run --impl "fma=$(FMA_BUILD)/cgref-driver" --level tolerant --quiet --max-failures 20

# --- vectors --------------------------------------------------------------------------
VECTOR_AREAS ?=

# The areas are cgspec.vectors.AREAS (each exports its case files); VECTOR_AREAS="clip uv" picks some.
vectors: venv apt-deps ## regenerate the generated vector files in cases/ (deterministic)
	$(PY) -m cgspec.vectors $(VECTOR_AREAS)

vectors-check: vectors ## make vectors, then fail if cases/ differs from what is committed
	@git diff --exit-code --stat -- cases/ || { echo "cases/ differs from what the generators write: run make vectors and commit"; exit 1; }

clean: ## remove build output (keeps the venv)
	rm -rf build impl-rust/target

# --- fuzzing the PPM decoders (spec/ppm.md#porting) -------------------------------------
# `make fuzz-ppm` (add -j2 to run both at once) builds and runs the C++ libFuzzer target
# (clang, ASan + UBSan: impl-cpp/fuzz/fuzz_ppm.cpp) and the Rust cargo-fuzz target
# (impl-rust/fuzz, fuzz_ppm) for FUZZ_SECONDS each, seeded with every input of
# cases/ppm/decode.json. Corpora, logs and crash artifacts stay in build/fuzz/ (and
# cargo-fuzz's own folders in impl-rust/fuzz/), all ignored by git. On a fresh Debian
# machine it installs clang with its libFuzzer and sanitizer runtimes (apt: clang,
# libclang-rt-14-dev) and cargo-fuzz (crates.io); cargo-fuzz needs nightly Rust: the
# rustup nightly toolchain when there is one, else stable with RUSTC_BOOTSTRAP=1.

FUZZ_SECONDS  ?= 600
FUZZ_DIR      := build/fuzz
FUZZ_APT      := clang libclang-rt-14-dev
FUZZ_CXXFLAGS := -std=c++17 -g -O1 -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined \
                 -fno-sanitize-recover=undefined
FUZZ_CARGO     = $(shell rustup run nightly cargo --version >/dev/null 2>&1 && echo "cargo +nightly" || echo "env RUSTC_BOOTSTRAP=1 cargo")
FUZZ_FLAGS     = -max_total_time=$(FUZZ_SECONDS) -print_final_stats=1 -timeout=10 -dict=$(CURDIR)/$(FUZZ_DIR)/ppm.dict

.PHONY: fuzz-ppm fuzz-ppm-deps fuzz-ppm-seeds fuzz-ppm-cpp fuzz-ppm-rust

fuzz-ppm: fuzz-ppm-cpp fuzz-ppm-rust ## libFuzzer and cargo-fuzz on the PPM decoders, FUZZ_SECONDS each

fuzz-ppm-deps: apt-deps ## clang with libFuzzer and sanitizers, cargo-fuzz
	$(call apt_install,$(FUZZ_APT))
	@command -v cargo-fuzz >/dev/null || $(CARGO) install cargo-fuzz --locked

fuzz-ppm-seeds: venv ## the fuzz seed corpus (every input of cases/ppm/decode.json) and dictionary
	@mkdir -p $(FUZZ_DIR)/seeds_ppm $(FUZZ_DIR)/corpus_ppm_cpp $(FUZZ_DIR)/corpus_ppm_rust \
	  $(FUZZ_DIR)/artifacts_cpp $(FUZZ_DIR)/artifacts_rust
	@$(PY) -c 'from cgspec.vectors.ppm import write_fuzz_seeds; write_fuzz_seeds("$(FUZZ_DIR)/seeds_ppm")'
	@printf '%s\n' '"P6"' '"P5"' '"P3"' '"P2"' '"#"' '"\x0a"' '"\x0d\x0a"' '"\x0b"' '"\x0c"' '"\x09"' \
	  '"255"' '"256"' '"65535"' '"65536"' '"4096"' '"16777216"' '"16777217"' '"0"' '"="' '"=="' \
	  > $(FUZZ_DIR)/ppm.dict

fuzz-ppm-cpp: fuzz-ppm-deps fuzz-ppm-seeds ## the C++ libFuzzer target (ASan + UBSan)
	clang++ $(FUZZ_CXXFLAGS) -Iimpl-cpp/include -Iimpl-cpp/driver impl-cpp/fuzz/fuzz_ppm.cpp \
	  impl-cpp/src/ppm.cpp impl-cpp/src/texture.cpp impl-cpp/src/numerics.cpp impl-cpp/driver/wire_ppm.cpp -o $(FUZZ_DIR)/fuzz_ppm
	$(FUZZ_DIR)/fuzz_ppm $(FUZZ_FLAGS) -artifact_prefix=$(FUZZ_DIR)/artifacts_cpp/ \
	  $(FUZZ_DIR)/corpus_ppm_cpp $(FUZZ_DIR)/seeds_ppm 2>&1 | tee $(FUZZ_DIR)/fuzz_ppm_cpp.log | grep -v '^#[0-9]*.*\(REDUCE\|NEW\)'

fuzz-ppm-rust: fuzz-ppm-deps fuzz-ppm-seeds ## the Rust cargo-fuzz target
	cd impl-rust/fuzz && $(FUZZ_CARGO) fuzz run fuzz_ppm $(CURDIR)/$(FUZZ_DIR)/corpus_ppm_rust \
	  $(CURDIR)/$(FUZZ_DIR)/seeds_ppm -- $(FUZZ_FLAGS) -artifact_prefix=$(CURDIR)/$(FUZZ_DIR)/artifacts_rust/ \
	  2>&1 | tee $(CURDIR)/$(FUZZ_DIR)/fuzz_ppm_rust.log | grep -v '^#[0-9]*.*\(REDUCE\|NEW\)'

# --- grading (spec/grading.md) ----------------------------------------------------------
# `make test-grade`: the grading suite — rubrics, scores and formats, each sandbox limit
# against a hostile fake, the four starter kits built and graded, and the end-to-end demo.
# `make test-report`: `cgspec report` in headless Chromium (Debian's chromium driven by
# playwright-core from npm; no browser download); the screenshot is build/report/report.png.
# `make grade-demo`: the issue's "done when" through the cgspec command (build/grade-demo).
# On a fresh Debian machine they install what they need: a JDK and Maven for the Java kit,
# chromium and node for the report test, then `npm ci` in runner/tests/html.
# The sandbox's namespaces come from bubblewrap; the hostile tests drop CAP_SYS_ADMIN with capsh
# (libcap2-bin) and switch to nobody with setpriv (util-linux). `make grade-attacks` runs the
# hostile submissions in every mode and prints the attacks x modes table of spec/grading.md.
REPORT_DIR := build/report
HTML_TEST  := runner/tests/html
APT_PACKAGES += bubblewrap libcap2-bin

GRADE_APT  := default-jdk-headless:javac maven:mvn
REPORT_APT := chromium nodejs:node npm:npm

.PHONY: test-grade test-report grade-demo grade-deps report-deps grade-attacks

grade-deps: apt-deps ## a JDK and Maven, for the Java starter kit
	$(call apt_install,$(GRADE_APT))

test-grade: venv build grade-deps ## the grading suite: rubrics, formats, sandbox layers, hostile submissions, platforms, kits, demo
	CGSPEC_SLOW=1 $(PY) -m pytest -q runner/tests/grade

grade-demo: venv build ## scaffold and grade a kit, the references and a broken program (build/grade-demo)
	$(PY) -m cgspec.grade.demo build/grade-demo

grade-attacks: venv grade-deps ## the hostile submissions in every mode, and the measured attacks x modes table
	@mkdir -p build && rm -f build/grade-attacks.jsonl
	CGSPEC_HOSTILE_MODES=all CGSPEC_HOSTILE_TABLE=$(CURDIR)/build/grade-attacks.jsonl $(PY) -m pytest -q runner/tests/grade/test_grade_hostile.py
	@cd runner/tests/grade && $(CURDIR)/$(PY) hostile_modes.py $(CURDIR)/build/grade-attacks.jsonl

report-deps: ## chromium, node and npm, then npm ci in runner/tests/html (playwright-core)
	$(call apt_install,$(REPORT_APT))
	@[ $(HTML_TEST)/node_modules/.package-lock.json -nt $(HTML_TEST)/package-lock.json ] || \
	  (cd $(HTML_TEST) && npm ci --no-audit --no-fund --loglevel=error)

test-report: venv report-deps ## cgspec report opened in headless Chromium (screenshot in build/report)
	@mkdir -p $(REPORT_DIR)
	$(CGSPEC) run --impl python --impl 'broken=env MUTANT=cs-order $(PY) runner/tests/fakes/mutant_python.py' \
	  --op 'clip.*' --format json --output $(REPORT_DIR)/results.json --quiet || [ $$? = 1 ]
	$(CGSPEC) report $(REPORT_DIR)/results.json -o $(REPORT_DIR)/report.html
	cd $(HTML_TEST) && RESULTS=$(CURDIR)/$(REPORT_DIR)/results.json REPORT=$(CURDIR)/$(REPORT_DIR)/report.html \
	  SCREENSHOT=$(CURDIR)/$(REPORT_DIR)/report.png node --test report.test.mjs

# --- mutation score and benchmarks --------------------------------------------------------
# `make mutation`: cosmic-ray mutates impl-python's modules one change at a time (in a copy
# under build/mutation/) and `python -m cgspec.mutation check` runs the vectors on each
# mutant; prints the share killed and every survivor (MUTATION_MODULES to choose).
# `make bench`: runner checks/s against each driver's own streaming rate, the whole suite's
# wall time, fuzz examples/s against hypothesis alone and the drivers, and fuzzing over 1 and
# 2 workers and a LocalCluster: every figure a ratio to a baseline from the same run
# (BENCH_BEFORE=REV also times that revision's runner; see runner/cgspec/bench.py).
MUTATION_MODULES ?= clip.py
BENCH_BEFORE ?=
.PHONY: mutation bench bench-fuzz

# cosmic-ray and its pins, in the same venv.
$(VENV)/.mutation: requirements-mutation.txt | venv
	$(VENV)/bin/pip install -q --disable-pip-version-check -r requirements-mutation.txt
	touch $@

mutation: venv $(VENV)/.mutation ## cosmic-ray mutants of impl-python scored by the vectors (MUTATION_MODULES)
	$(PY) -m cgspec.mutation $(foreach m,$(MUTATION_MODULES),--module $(m)) --json build/mutation/results.json

bench: venv build ## speed of run and fuzz as ratios to baselines measured in the same run
	$(PY) -m cgspec.bench $(if $(BENCH_BEFORE),--before $(BENCH_BEFORE))

bench-fuzz: bench ## the old name of make bench

# --- rendering the lecture's pictures (spec/render.md) ---------------------------
# `make gallery`: every gallery/ scene at full size with the three references, one after
# another; the page and PNGs in build/gallery and each one's render time as a ratio to the
# reference's in the same run (the Python reference takes several minutes). `make test-gallery`: a small
# gallery with a student renderer whose bump gradient is swapped, checked in headless
# Chromium (the same browser setup as test-report).
GALLERY_DIR := build/gallery
.PHONY: gallery test-gallery gallery-scenes gallery-vectors

gallery: venv build ## render every gallery scene with python, cpp and rust; page and times (x the reference)
	$(CGSPEC) gallery $(IMPLS) --serial -o $(GALLERY_DIR)

gallery-scenes: venv ## rewrite gallery/*.json and gallery/images from cgspec.gallery.SCENES
	$(PY) -m cgspec.gallery --write-scenes

gallery-vectors: venv ## rewrite gallery/vectors (16 x 16 oracle images, a minute) and gallery/rubric.toml
	$(PY) -m cgspec.gallery --write-vectors

test-gallery: venv report-deps ## the gallery page in headless Chromium, with a deliberately wrong student
	@mkdir -p build/gallery-test
	$(CGSPEC) gallery --impl python --impl 'student=env BUG=swap-bu-bv $(PY) runner/tests/fakes/render_student.py' \
	  --reference python --size 32 --scene 'Big Sphere with Squares' --scene 'Plane with Horizontal Wave' \
	  -o build/gallery-test || [ $$? = 1 ]
	cd $(HTML_TEST) && GALLERY=$(CURDIR)/build/gallery-test/index.html SCREENSHOT=$(CURDIR)/build/gallery-test/page.png \
	  node --test gallery.test.mjs

# The clip drawings of the report (runner/tests/html/clip_drawing.test.mjs), on test-report's output.
.PHONY: test-report-drawings
test-report-drawings: test-report ## the report's drawing of a failing clip case, in headless Chromium
	cd $(HTML_TEST) && RESULTS=$(CURDIR)/$(REPORT_DIR)/results.json REPORT=$(CURDIR)/$(REPORT_DIR)/report.html \
	  SCREENSHOT=$(CURDIR)/$(REPORT_DIR)/clip-drawing.png node --test clip_drawing.test.mjs

# --- packaging, releases, the vectors in other test runners --------------------
# `make dist` stages runner/ + impl-python/cgref + spec/, cases/, CHANGELOG.md (as
# cgspec/_data) and builds one pure-Python wheel into dist/ (tools/dist.py). `make test-dist`
# installs it into fresh venvs on Python 3.10 and 3.13 (pyenv, where present) and uses it from
# an empty folder. `make release-check`: no released id's expectation changed silently.
DIST_DIR := dist
.PHONY: dist test-dist release-check

dist: venv ## build the cgspec wheel (runner, spec, catalogue, schemas, vectors, cgref) into dist/
	$(PY) tools/dist.py --out $(DIST_DIR)

test-dist: dist ## install the wheel into fresh 3.10 / 3.13 venvs and use it from an empty folder
	CGSPEC_WHEEL=$$(ls $(DIST_DIR)/cgspec-*.whl) $(PY) -m pytest -q runner/tests/test_dist_wheel.py

release-check: venv ## every released vector id unchanged or listed in CHANGELOG.md
	$(PY) -m cgspec.releases check

# The C++ package: cmake --install, find_package(cgref) from impl-cpp/cmake/consumer, whose
# GoogleTest tests are the vectors (cgspec/gtest.h): about a minute.
.PHONY: test-cpp-package

test-cpp-package: venv build-cpp ## install the C++ library and build a find_package(cgref) consumer whose gtests are the vectors
	$(PY) -m pytest -q runner/tests/test_cpp_package.py

# The crate cgref as crates.io would take it; cgspec-vectors' own tests run in test-rust.
.PHONY: test-rust-crate

test-rust-crate: apt-deps ## cargo package --list and cargo publish --dry-run for the crate cgref
	$(CARGO) package --list --allow-dirty --manifest-path $(RUST_MANIFEST) -p cgref
	$(CARGO) publish --dry-run --allow-dirty --quiet --manifest-path $(RUST_MANIFEST) -p cgref

# The spec as a static site (MkDocs; mkdocs.yml, docs/site/hooks.py): each section with its
# vectors inline, the spec's own <a id> anchors (clip.html#lb-rule), works from file://.
SITE_DIR := build/site
.PHONY: site test-site

$(VENV)/.site: requirements-site.txt | venv
	$(VENV)/bin/pip install -q --disable-pip-version-check -r requirements-site.txt
	touch $@

site: venv $(VENV)/.site ## render the spec with its vectors inline into build/site (open build/site/index.html)
	$(VENV)/bin/mkdocs build -q -f mkdocs.yml -d $(SITE_DIR)

test-site: site report-deps ## the site in headless Chromium: sections list their vectors, every link resolves
	cd $(HTML_TEST) && SITE=$(CURDIR)/$(SITE_DIR) CASES=$(CURDIR)/cases node --test site.test.mjs

# How popular libraries fare (peers/): adapters for pygame, OpenCV, Shapely, Pillow and netpbm,
# installed into their own venv (build/peers/venv, not the runner's), run at the tolerant level;
# writes docs/peers.md. Not part of make test (it downloads the libraries); its logic is tested
# without them in runner/tests/test_peers.py.
PEERS_VENV := build/peers/venv
.PHONY: peers

$(PEERS_VENV)/.installed: peers/requirements.txt
	python3 -m venv $(PEERS_VENV)
	$(PEERS_VENV)/bin/pip install -q --disable-pip-version-check -r peers/requirements.txt
	touch $@

peers: venv apt-deps $(PEERS_VENV)/.installed ## run the vectors on pygame, OpenCV, Shapely, Pillow, netpbm; write docs/peers.md
	$(PY) peers/run.py --python $(PEERS_VENV)/bin/python

.PHONY: test-cpp-kit
test-cpp-kit: venv build-cpp ## the C++ starter kit's GoogleTest vectors against an installed cgref (builds a kit: a few minutes)
	CGSPEC_SLOW=1 $(PY) -m pytest -q runner/tests/test_cpp_package.py
