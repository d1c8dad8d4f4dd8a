# Every push and pull request: .ci/run as root in Debian 12, the platform the README sets up.
name: CI
on: [push, pull_request]
jobs:
  ci:
    runs-on: ubuntu-latest
    container: debian:12
    timeout-minutes: 90
    steps:
      # The checkout needs git in the container (else it fetches a tarball without history, and
      # --version could not name the commit).
      - name: Install git
        run: apt-get update -qq && apt-get install -y -qq --no-install-recommends git ca-certificates
      - uses: actions/checkout@v4
      # The workspace belongs to the runner's user, the container runs as root.
      - name: Trust the workspace
        run: git config --global --add safe.directory "$GITHUB_WORKSPACE"
      - name: Build and test
        run: bash .ci/run
