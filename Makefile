# cgspec: the entry point for people and CI. `make test` on a fresh Debian machine installs
# what is missing (apt packages, a venv with pinned pip packages, cargo crates), builds the
# three reference implementations, runs their native tests, validates the vectors, tests
# the runner and runs the conformance matrix. Every step is idempotent and quick when done.

SHELL      := /bin/bash
.SHELLFLAGS := -eu -o pipefail -c
VENV       := .venv
PY         := $(VENV)/bin/python
CGSPEC     := $(VENV)/bin/cgspec
STAMP      := $(VENV)/.installed
CPP_BUILD  := build/cpp
CARGO      ?= cargo
RUST_MANIFEST := impl-rust/Cargo.toml
APT_PACKAGES := cmake ninja-build g++ nlohmann-json3-dev libgtest-dev
SUDO       := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
IMPLS      := --impl python --impl cpp --impl rust

.PHONY: help setup apt-deps venv build build-cpp build-rust test test-python test-cpp test-rust \
        test-runner test-properties validate conformance vectors vectors-check fuzz fuzz-ci clean

help:
	@echo "make test         every language's tests, vector validation, runner tests, conformance"
	@echo "make conformance  build the three implementations and print the op x implementation matrix"
	@echo "make vectors      regenerate the oracle-generated vector files"
	@echo "make fuzz         long differential fuzzing and property runs (not part of make test)"
	@echo "make clean        remove build output (keeps the venv)"

# --- setup ----------------------------------------------------------------------------
apt-deps:
	@missing=$$(for p in $(APT_PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "installing apt packages: $$missing"; \
	  $(SUDO) apt-get update -qq && $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing; \
	fi
	@command -v $(CARGO) >/dev/null || { echo "cargo not found: install Rust (rustup) first"; exit 1; }

$(STAMP): requirements.txt runner/pyproject.toml impl-python/pyproject.toml
	python3 -m venv $(VENV)
	$(VENV)/bin/pip install -q --disable-pip-version-check -r requirements.txt
	$(VENV)/bin/pip install -q --disable-pip-version-check --no-deps -e runner -e impl-python
	touch $@

venv: $(STAMP)

setup: apt-deps venv

# --- build ----------------------------------------------------------------------------
build: build-cpp build-rust

$(CPP_BUILD)/build.ninja: impl-cpp/CMakeLists.txt | apt-deps
	cmake -S impl-cpp -B $(CPP_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release

build-cpp: apt-deps $(CPP_BUILD)/build.ninja
	cmake --build $(CPP_BUILD) -j2

build-rust: apt-deps
	$(CARGO) build --release --quiet --manifest-path $(RUST_MANIFEST)

# --- tests ----------------------------------------------------------------------------
test: test-python test-cpp test-rust validate vectors-check test-runner conformance test-properties fuzz-ci

test-python: venv
	$(PY) -m pytest -q impl-python/tests

test-cpp: build-cpp
	ctest --test-dir $(CPP_BUILD) --output-on-failure -j2

test-rust: build-rust
	$(CARGO) test --release --quiet --manifest-path $(RUST_MANIFEST)

validate: venv
	$(CGSPEC) validate

test-runner: venv
	$(PY) -m pytest -q runner/tests --ignore=runner/tests/properties

# Invariants, through the protocol, against the three references (bounded, deterministic profile).
test-properties: venv build
	CGSPEC_PROFILE=ci $(PY) -m pytest -q runner/tests/properties

# Differential fuzzing across the three references: a short run for CI, a long one by hand.
fuzz-ci: venv build
	$(CGSPEC) fuzz $(IMPLS) --profile ci

# The long profile: properties and differential fuzzing, for FUZZ_MINUTES-ish (see the closing notes).
fuzz: venv build
	CGSPEC_PROFILE=long $(PY) -m pytest -q runner/tests/properties
	$(CGSPEC) fuzz $(IMPLS) --profile long

conformance: venv build
	$(CGSPEC) run $(IMPLS) --quiet --max-failures 10

# --- vectors --------------------------------------------------------------------------
VECTOR_AREAS := $(patsubst runner/cgspec/vectors/hand_%.py,%,$(wildcard runner/cgspec/vectors/hand_*.py))

vectors: venv
	@for area in $(VECTOR_AREAS); do echo "generating $$area"; $(PY) -m cgspec.vectors.$$area; done

# The committed oracle vectors must be exactly what the generators write.
vectors-check: vectors
	@git diff --exit-code --stat -- cases/ || { echo "cases/ differs from what the generators write: run make vectors and commit"; exit 1; }

clean:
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
# The PPM vector generator runs netpbm's programs, so apt-deps installs netpbm too.
APT_PACKAGES += netpbm
vectors: apt-deps

FUZZ_SECONDS  ?= 600
FUZZ_DIR      := build/fuzz
FUZZ_APT      := clang libclang-rt-14-dev
FUZZ_CXXFLAGS := -std=c++17 -g -O1 -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined \
                 -fno-sanitize-recover=undefined
FUZZ_CARGO     = $(shell rustup run nightly cargo --version >/dev/null 2>&1 && echo "cargo +nightly" || echo "env RUSTC_BOOTSTRAP=1 cargo")
FUZZ_FLAGS     = -max_total_time=$(FUZZ_SECONDS) -print_final_stats=1 -timeout=10 -dict=$(CURDIR)/$(FUZZ_DIR)/ppm.dict

.PHONY: fuzz-ppm fuzz-ppm-deps fuzz-ppm-seeds fuzz-ppm-cpp fuzz-ppm-rust

fuzz-ppm: fuzz-ppm-cpp fuzz-ppm-rust

fuzz-ppm-deps: apt-deps
	@missing=$$(for p in $(FUZZ_APT); do dpkg -s $$p >/dev/null 2>&1 || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "installing apt packages: $$missing"; \
	  $(SUDO) apt-get update -qq && $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing; \
	fi
	@command -v cargo-fuzz >/dev/null || $(CARGO) install cargo-fuzz --locked

fuzz-ppm-seeds: venv
	@mkdir -p $(FUZZ_DIR)/seeds_ppm $(FUZZ_DIR)/corpus_ppm_cpp $(FUZZ_DIR)/corpus_ppm_rust \
	  $(FUZZ_DIR)/artifacts_cpp $(FUZZ_DIR)/artifacts_rust
	@$(PY) -c 'from cgspec.vectors.ppm import write_fuzz_seeds; write_fuzz_seeds("$(FUZZ_DIR)/seeds_ppm")'
	@printf '%s\n' '"P6"' '"P5"' '"P3"' '"P2"' '"#"' '"\x0a"' '"\x0d\x0a"' '"\x0b"' '"\x0c"' '"\x09"' \
	  '"255"' '"256"' '"65535"' '"65536"' '"4096"' '"16777216"' '"16777217"' '"0"' '"="' '"=="' \
	  > $(FUZZ_DIR)/ppm.dict

fuzz-ppm-cpp: fuzz-ppm-deps fuzz-ppm-seeds
	clang++ $(FUZZ_CXXFLAGS) -Iimpl-cpp/include -Iimpl-cpp/driver impl-cpp/fuzz/fuzz_ppm.cpp \
	  impl-cpp/src/ppm.cpp impl-cpp/driver/wire_ppm.cpp -o $(FUZZ_DIR)/fuzz_ppm
	$(FUZZ_DIR)/fuzz_ppm $(FUZZ_FLAGS) -artifact_prefix=$(FUZZ_DIR)/artifacts_cpp/ \
	  $(FUZZ_DIR)/corpus_ppm_cpp $(FUZZ_DIR)/seeds_ppm 2>&1 | tee $(FUZZ_DIR)/fuzz_ppm_cpp.log | grep -v '^#[0-9]*.*\(REDUCE\|NEW\)'

fuzz-ppm-rust: fuzz-ppm-deps fuzz-ppm-seeds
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
REPORT_DIR := build/report
HTML_TEST  := runner/tests/html

.PHONY: test-grade test-report grade-demo grade-deps report-deps
test: test-grade test-report

grade-deps: apt-deps
	@missing=""; command -v javac >/dev/null || missing="$$missing default-jdk-headless"; \
	command -v mvn >/dev/null || missing="$$missing maven"; \
	if [ -n "$$missing" ]; then \
	  echo "installing apt packages:$$missing"; \
	  $(SUDO) apt-get update -qq && $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing; \
	fi

test-grade: venv build grade-deps
	CGSPEC_SLOW=1 $(PY) -m pytest -q runner/tests/grade

grade-demo: venv build
	$(PY) -m cgspec.grade.demo build/grade-demo

report-deps:
	@missing=""; [ -x /usr/bin/chromium ] || missing="$$missing chromium"; \
	command -v node >/dev/null || missing="$$missing nodejs"; command -v npm >/dev/null || missing="$$missing npm"; \
	if [ -n "$$missing" ]; then \
	  echo "installing apt packages:$$missing"; \
	  $(SUDO) apt-get update -qq && $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing; \
	fi
	@[ $(HTML_TEST)/node_modules/.package-lock.json -nt $(HTML_TEST)/package-lock.json ] || \
	  (cd $(HTML_TEST) && npm ci --no-audit --no-fund --loglevel=error)

test-report: venv report-deps
	@mkdir -p $(REPORT_DIR)
	$(CGSPEC) run --impl python --impl 'broken=env MUTANT=cs-order $(PY) runner/tests/fakes/mutant_python.py' \
	  --op 'clip.*' --format json --output $(REPORT_DIR)/results.json --quiet || [ $$? = 1 ]
	$(CGSPEC) report $(REPORT_DIR)/results.json -o $(REPORT_DIR)/report.html
	cd $(HTML_TEST) && RESULTS=$(CURDIR)/$(REPORT_DIR)/results.json REPORT=$(CURDIR)/$(REPORT_DIR)/report.html \
	  SCREENSHOT=$(CURDIR)/$(REPORT_DIR)/report.png node --test report.test.mjs

# --- mutation score and benchmarks (issue 5) ----------------------------------------------
# `make mutation`: cosmic-ray mutates impl-python's modules one change at a time (in a copy
# under build/mutation/) and `python -m cgspec.mutation check` runs the vectors on each
# mutant; prints the share killed and every survivor (MUTATION_MODULES to choose).
# `make bench-fuzz`: protocol round-trip cost per call for each implementation and
# differential examples per second, each as a ratio to a baseline measured in the same run.
MUTATION_MODULES ?= clip.py
.PHONY: mutation bench-fuzz

$(VENV)/.mutation: requirements-mutation.txt | venv
	$(VENV)/bin/pip install -q --disable-pip-version-check -r requirements-mutation.txt
	touch $@

mutation: venv $(VENV)/.mutation
	$(PY) -m cgspec.mutation $(foreach m,$(MUTATION_MODULES),--module $(m)) --json build/mutation/results.json

bench-fuzz: venv build
	$(PY) -m cgspec.bench

# --- packaging, releases, the vectors in other test runners (issue 15) --------------------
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
test: test-cpp-package

test-cpp-package: venv build-cpp ## install the C++ library and build a find_package(cgref) consumer whose gtests are the vectors
	$(PY) -m pytest -q runner/tests/test_cpp_package.py

# The crate cgref as crates.io would take it; cgspec-vectors' own tests run in test-rust.
.PHONY: test-rust-crate
test: test-rust-crate

test-rust-crate: apt-deps ## cargo package --list and cargo publish --dry-run for the crate cgref
	$(CARGO) package --list --allow-dirty --manifest-path $(RUST_MANIFEST) -p cgref
	$(CARGO) publish --dry-run --allow-dirty --quiet --manifest-path $(RUST_MANIFEST) -p cgref

# The spec as a static site (MkDocs; mkdocs.yml, docs/site/hooks.py): each section with its
# vectors inline, the spec's own <a id> anchors (clip.html#lb-rule), works from file://.
SITE_DIR := build/site
.PHONY: site test-site
test: test-site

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
