# Two commands: `make test` sets up and runs every test; `make run` is the
# main job until the playground lands.
SHELL := /bin/bash
CARGO ?= cargo

.PHONY: test run bench fidelity setup

# The toolchain is the machine's rustup; nothing else to install yet.
setup:
	@command -v $(CARGO) >/dev/null || { echo "cargo not found: install Rust with rustup (https://rustup.rs)"; exit 1; }

test: setup
	$(CARGO) test --release --all-targets
	$(CARGO) test --release --doc

run: setup
	$(CARGO) run --release -- run --preset eq16

bench: setup
	$(CARGO) bench --bench steps

# The README's fidelity table: trace shapes over 20 seeds, defaults and variants.
fidelity: setup
	$(CARGO) run --release --example fidelity -- 20

# The example reproduction report committed under docs/report/: every
# experiment of the paper over 20 seeds, claims table, traces, SVG figures.
.PHONY: report
report: setup
	$(CARGO) run --release -- reproduce --seeds 20 --out docs/report
