# Publishes the playground on GitHub Pages at https://<user>.github.io/<repo>/
# on every push to main: `make site` builds site/ (the engine optimised for
# size, no test hooks) and the official Pages actions deploy it. Turn it on
# once under Settings → Pages → Source: GitHub Actions (docs/guide.md). Debian, as
# in ci.yml: the Makefile installs binaryen (wasm-opt) with apt-get there.
name: pages
on:
  push:
    branches: [main]
  workflow_dispatch:
permissions:
  contents: read
  pages: write
  id-token: write
concurrency:
  group: pages
  cancel-in-progress: false
jobs:
  build:
    runs-on: ubuntu-latest
    container: node:20-bookworm
    timeout-minutes: 45
    steps:
      - uses: actions/checkout@v4
      - name: rustup (the toolchain itself comes from rust-toolchain.toml)
        run: |
          curl --proto '=https' --tlsv1.2 -sSf https://sh.rustup.rs | sh -s -- -y --profile minimal --default-toolchain none
          echo "$HOME/.cargo/bin" >> "$GITHUB_PATH"
      - run: make site
        env:
          CARGO_TERM_COLOR: never
      - uses: actions/configure-pages@v5
      - uses: actions/upload-pages-artifact@v4
        with:
          path: site
  deploy:
    needs: build
    runs-on: ubuntu-latest
    environment:
      name: github-pages
      url: ${{ steps.deployment.outputs.page_url }}
    steps:
      - id: deployment
        uses: actions/deploy-pages@v4
