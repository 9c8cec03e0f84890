# Two commands on a fresh machine:
#   make play   installs what is missing, builds the WebAssembly engine and
#               serves the playground at http://127.0.0.1:8000
#   make test   installs what the tests need (Chromium, ChromeDriver, npm
#               packages, wasm-bindgen) and runs every test
# To publish:
#   make site   writes the page as static files in site/ (GitHub Pages or
#               any static host; .github/workflows/pages.yml calls it)
SHELL := /bin/bash
CARGO ?= cargo
PORT ?= 8000
# wasm-bindgen-cli must be exactly the version Cargo.lock pins.
WASM_BINDGEN_VERSION := $(shell awk '/^name = "wasm-bindgen"$$/ {getline; gsub(/[^0-9.]/, ""); print; exit}' Cargo.lock)
WASM_TARGET := wasm32-unknown-unknown
WASM_OUT := target/$(WASM_TARGET)/release/nestedq.wasm
SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
export CHROMEDRIVER ?= /usr/bin/chromedriver
# make test's native build (test-native; the CLI the browser tests run and the
# fuzz seeds' writer reuse it): the release profile without its link-time
# optimisation and with 16 codegen units, so that both cores compile the
# engine's biggest crates (one unit each was most of the build on 2 cores;
# thin LTO of each of some 30 binaries was 20 min of the 35, before). Same
# optimisation level for the engine, same code, same results; the CLI as
# installed (cargo build --release) and the wasm builds keep one unit and
# the LTO. The dependencies only the tests and the benchmark's harness use
# are optimised less (opt-level 1: 48 s of compiling instead of 78).
NATIVE_TEST_CARGO := CARGO_PROFILE_RELEASE_LTO=false CARGO_PROFILE_RELEASE_CODEGEN_UNITS=16 $(CARGO) \
  $(foreach p,criterion proptest regex-syntax regex-automata zerocopy,--config profile.release.package.$(p).opt-level=1)
# What make test builds natively: everything but the examples (developers'
# tools, which clippy --all-targets checks); the benchmark runs once as a test.
NATIVE_TEST_TARGETS := --lib --bins --tests --benches
# make site builds its engine in a target directory of its own, so that it
# and make wasm (the same crate with other features) can compile at once.
SITE_TARGET_DIR := target/site-cargo

.PHONY: test lint play wasm site setup-site bench-site run bench fidelity setup setup-wasm setup-npm setup-browser test-native test-wasm test-e2e bench-browser setup-fuzz fuzz-seeds test-fuzz fuzz bench-memory

# The toolchain is rustup's, pinned by rust-toolchain.toml (with rustfmt,
# clippy and the wasm32 target); rustup installs it on first use.
setup:
	@command -v $(CARGO) >/dev/null || { echo "cargo not found: install Rust with rustup (https://rustup.rs)"; exit 1; }
	@rustup show active-toolchain >/dev/null || rustup toolchain install

setup-wasm: setup
	@rustup target list --installed | grep -qx $(WASM_TARGET) || rustup target add $(WASM_TARGET)
	@if [ "$$(wasm-bindgen --version 2>/dev/null | awk '{print $$2}')" != "$(WASM_BINDGEN_VERSION)" ]; then \
	  echo "installing wasm-bindgen-cli $(WASM_BINDGEN_VERSION) (about 5 minutes, once)"; \
	  $(CARGO) install wasm-bindgen-cli --version $(WASM_BINDGEN_VERSION) --locked \
	  || $(CARGO) install wasm-bindgen-cli --version $(WASM_BINDGEN_VERSION); \
	fi

# npm packages (uPlot for the page, playwright-core for the browser tests),
# exactly as package-lock.json pins them; uPlot is copied next to the page.
setup-npm: node_modules/.installed www/vendor/uPlot.esm.js
node_modules/.installed: package.json package-lock.json
	npm ci --no-audit --no-fund
	@touch $@
www/vendor/uPlot.esm.js: node_modules/.installed
	@mkdir -p www/vendor
	cp node_modules/uplot/dist/uPlot.esm.js node_modules/uplot/dist/uPlot.min.css node_modules/uplot/LICENSE www/vendor/

# Debian's Chromium and ChromeDriver (never a downloaded browser).
setup-browser:
	@command -v chromium >/dev/null && command -v chromedriver >/dev/null || { \
	  $(SUDO) apt-get update && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y chromium chromium-driver; }

# The engine compiled to WebAssembly, with its JS glue, in www/pkg/ (with
# the test hooks: the browser tests force a panic through them).
wasm: setup-wasm
	@mkdir -p target
	$(CARGO) build --release --lib --target $(WASM_TARGET) --no-default-features --features test-hooks
	wasm-bindgen --target web --out-dir www/pkg $(WASM_OUT)

# Debian's binaryen, for wasm-opt (make site).
setup-site:
	@command -v wasm-opt >/dev/null || { \
	  $(SUDO) apt-get update && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y binaryen; }

# The published page: a static folder site/ with what the page needs and
# nothing the tests need (no test hooks, no .d.ts), for any static host, also
# under a sub-path. The engine is built without the test hooks in the
# release profile, in its own target directory (make wasm can build at the
# same time), and shrunk by wasm-opt -Oz before wasm-bindgen (binaryen 108
# mis-writes wasm-bindgen's externref table when run after it).
SITE_BUILD := target/site
site: setup-wasm setup-npm setup-site
	@command -v wasm-opt >/dev/null || { echo "make site: wasm-opt (binaryen) not found; make setup-site installs it"; exit 1; }
	@command -v wasm-bindgen >/dev/null || { echo "make site: wasm-bindgen not found; make setup-wasm installs it"; exit 1; }
	@test -f www/vendor/uPlot.esm.js || { echo "make site: www/vendor/uPlot.esm.js missing; make setup-npm copies it"; exit 1; }
	rm -rf site $(SITE_BUILD) && mkdir -p $(SITE_BUILD)/opt
	CARGO_TARGET_DIR=$(SITE_TARGET_DIR) $(CARGO) build --release --lib --target $(WASM_TARGET) --no-default-features
	cp $(SITE_TARGET_DIR)/$(WASM_TARGET)/release/nestedq.wasm $(SITE_BUILD)/nestedq.wasm
	wasm-opt -Oz $(SITE_BUILD)/nestedq.wasm -o $(SITE_BUILD)/opt/nestedq.wasm
	wasm-bindgen --target web --no-typescript --out-dir $(SITE_BUILD)/pkg $(SITE_BUILD)/opt/nestedq.wasm
	mkdir -p site/pkg site/vendor
	cp -r www/index.html www/style.css www/favicon.svg www/js site/
	find site -name '*.md' -delete
	cp www/vendor/uPlot.esm.js www/vendor/uPlot.min.css www/vendor/LICENSE site/vendor/
	cp $(SITE_BUILD)/pkg/nestedq.js $(SITE_BUILD)/pkg/nestedq_bg.wasm site/pkg/
	@echo "site/: $$(du -sb site | cut -f1) bytes; engine $$(stat -c %s site/pkg/nestedq_bg.wasm) bytes, $$(gzip -9c site/pkg/nestedq_bg.wasm | wc -c) gzipped"

play: wasm setup-npm
	node scripts/serve.mjs --port $(PORT)

test: lint test-native test-wasm test-e2e test-fuzz

# Formatting, every JavaScript module parsing, and clippy (warnings are
# errors) over everything that compiles: natively with every target, the
# wasm build (the only one that compiles src/wasm.rs) and the fuzz targets;
# the docs in clippy's profile, so that they reuse its checked dependencies.
# The fuzz targets (a workspace of their own) are checked while the rest is.
lint: setup-wasm
	$(CARGO) fmt --check
	cd fuzz && $(CARGO) fmt --check
	@# A page that does not load fails every e2e test slowly.
	node --experimental-vm-modules --no-warnings scripts/check-js.mjs $$(git ls-files 'www/js/*.js' 'scripts/*.mjs' 'tests/e2e/*.mjs' 'bench/*.mjs')
	$(MAKE) --no-print-directory -j2 --output-sync=target lint-engine lint-fuzz

.PHONY: lint-engine lint-fuzz
lint-engine:
	$(CARGO) clippy --release --all-targets -- -D warnings
	$(CARGO) clippy --release --lib --target $(WASM_TARGET) --no-default-features -- -D warnings
	RUSTDOCFLAGS='-D warnings' $(CARGO) doc --release --no-deps --lib
lint-fuzz:
	cd fuzz && $(CARGO) clippy --release --all-targets -- -D warnings

test-native: setup
	$(NATIVE_TEST_CARGO) test --release $(NATIVE_TEST_TARGETS)
	$(NATIVE_TEST_CARGO) test --release --doc

# The boundary in headless Chromium (tests/wasm.rs), held to native checksums.
# With make wasm's features, so that make wasm after it only runs wasm-bindgen
# (the engine is compiled once; serde_json's "alloc" in Cargo.toml makes the
# features of the test build's engine match).
test-wasm: setup-wasm setup-browser
	CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner \
	  $(CARGO) test --release --target $(WASM_TARGET) --no-default-features --features test-hooks --test wasm

# The page end to end in headless Chromium (tests/e2e/), screenshots in
# target/e2e/: www/ through the dev server, and site/ (what is published)
# through a plain static server under a sub-path (tests/e2e/site.test.mjs).
# scripts/e2e.mjs starts one Chromium and the two servers for every file and
# runs E2E_CONCURRENCY files at once (node --test --test-concurrency). One:
# a file keeps about 1.7 of the 2 cores busy (Chromium renders in software),
# so two at a time only contend (427-529 s and 980 CPU-s for the files,
# against 253 s one at a time; docs/notebook/2026-12-21-make-test-12-minutes.md).
E2E_CONCURRENCY ?= 1
# The files that compare with the native CLI run test-native's binary
# (NESTEDQ_CLI): `cargo run --release` would build the CLI once more, since
# without the dev-dependencies some dependencies have fewer features (6.5 min
# of the e2e files' time before). The build is nothing after test-native.
# make wasm and make site (one core each: one codegen unit) build together.
test-e2e: setup-wasm setup-npm setup-site setup-browser
	$(MAKE) --no-print-directory -j2 --output-sync=target wasm site
	$(NATIVE_TEST_CARGO) test --release $(NATIVE_TEST_TARGETS) --no-run
	NESTEDQ_CLI=$(CURDIR)/target/release/nestedq node scripts/e2e.mjs --concurrency $(E2E_CONCURRENCY)

# libFuzzer on every parser of outside input (fuzz/): configuration JSON,
# share links, snapshot files. `make test` runs a short bounded pass;
# `make fuzz` runs FUZZ_RUNS executions per target (docs/guide.md figures). No
# sanitizer: the engine has no unsafe code, and the stable toolchain has none.
FUZZ_TARGETS := config link snapshot
FUZZ_RUNS ?= 1000000
FUZZ_SMOKE_RUNS ?= 20000
# The smoke pass builds at opt-level 1 with 16 codegen units (cargo fuzz's
# release has opt-level 3 and one unit): 39 s alone and 45-60 s in clean
# make test runs, against 98 s before, on 2 cores; its runs are slower than
# make fuzz's (20,000 a target still take seconds).
FUZZ_SMOKE := CARGO_PROFILE_RELEASE_OPT_LEVEL=1 $(CARGO) fuzz
FUZZ_SMOKE_FLAGS := --sanitizer none -O --codegen-units 16
setup-fuzz: setup
	@command -v cargo-fuzz >/dev/null || $(CARGO) install cargo-fuzz --locked || $(CARGO) install cargo-fuzz

fuzz-seeds: setup
	$(NATIVE_TEST_CARGO) run --release --example fuzz_seeds -- fuzz/seeds

test-fuzz: setup-fuzz fuzz-seeds
	cd fuzz && $(FUZZ_SMOKE) build $(FUZZ_SMOKE_FLAGS)
	cd fuzz && for t in $(FUZZ_TARGETS); do mkdir -p corpus/$$t && \
	  $(FUZZ_SMOKE) run $(FUZZ_SMOKE_FLAGS) $$t corpus/$$t seeds/$$t -- -runs=$(FUZZ_SMOKE_RUNS) -max_len=131072 || exit 1; done

fuzz: setup-fuzz fuzz-seeds
	cd fuzz && for t in $(FUZZ_TARGETS); do mkdir -p corpus/$$t && \
	  $(CARGO) fuzz run --sanitizer none -O $$t corpus/$$t seeds/$$t -- -runs=$(FUZZ_RUNS) -max_len=131072 || exit 1; done

# Memory of a 10^8-step run, natively and in Chromium (docs/guide.md "Speed").
bench-memory: wasm setup-npm setup-browser
	$(CARGO) run --release --no-default-features --example memory -- 100000000
	$(CARGO) run --release --no-default-features --example memory -- 100000000 rooms
	$(CARGO) run --release --no-default-features --example memory -- 100000000 four-rooms
	node bench/memory.mjs 100000000
	node bench/memory.mjs 100000000 four-rooms

# Learning speed and frame rate of the page at maximum speed (docs/guide.md "Speed").
bench-browser: wasm setup-npm setup-browser
	node bench/browser.mjs

# The engine builds as shipped side by side, make wasm's and make site's
# (size and steps per second in one Chromium page; docs/guide.md "Publishing").
bench-site: wasm site setup-browser
	node bench/builds.mjs

# The Seeds panel in Chromium: 2 workers against 1, the main view's frame
# rate while workers run, memory of 8 rooms seeds (docs/guide.md "Speed").
.PHONY: bench-seeds
bench-seeds: wasm setup-npm setup-browser
	node bench/seeds.mjs

run: setup
	$(CARGO) run --release -- run --preset eq16

# Criterion's steps per second, then both settings timed in alternating
# batches in one process (the recommended / paper-literal ratio on 8 × 8).
bench: setup
	$(CARGO) bench --bench steps
	$(CARGO) run --release --no-default-features --example cost_ratio

# The fidelity table of docs/notebook/2026-12-13-fidelity-notes.md: trace shapes over 20 seeds, defaults and variants.
fidelity: setup
	$(CARGO) run --release --example fidelity -- 20

# The example reproduction report committed under docs/report/: every
# experiment of the paper over 20 seeds, claims table, traces, SVG figures
# (index.md, about 1 minute); then beyond the paper, both learner settings in
# five worlds with a 30 M-step budget (beyond.md, about 2 minutes on 2 cores).
.PHONY: report
report: setup
	$(CARGO) run --release -- reproduce --seeds 20 --out docs/report
	$(CARGO) run --release -- reproduce --beyond --seeds 20 --out docs/report
