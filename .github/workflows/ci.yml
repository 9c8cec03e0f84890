# Runs the README's test command, as .ci/run does, on every push and pull
# request. Debian, not Ubuntu: Debian's chromium and chromium-driver packages
# (which the Makefile installs) are real packages there, not snaps.
name: ci
on: [push, pull_request]
jobs:
  test:
    runs-on: ubuntu-latest
    container: node:20-bookworm
    timeout-minutes: 90
    steps:
      - uses: actions/checkout@v4
      - name: rustup (the toolchain itself comes from rust-toolchain.toml)
        run: |
          curl --proto '=https' --tlsv1.2 -sSf https://sh.rustup.rs | sh -s -- -y --profile minimal --default-toolchain none
          echo "$HOME/.cargo/bin" >> "$GITHUB_PATH"
      - run: bash .ci/run
