# Re-proves every derivation in derivations/ on each push (GitHub Actions). Set DERIVCHECK_GIT
# to the URL of the derivcheck repository and DERIVCHECK_REF to a tag or commit.
name: derivations
on: [push, pull_request]
jobs:
  derivations:
    runs-on: ubuntu-latest
    container: debian:bookworm
    env:
      DERIVCHECK_GIT: https://example.invalid/derivcheck.git   # replace
      DERIVCHECK_REF: main                                     # better: a tag or commit
    steps:
      - name: Debian packages
        run: |
          apt-get update -qq
          apt-get install -y -qq --no-install-recommends ca-certificates git \
            build-essential cmake ninja-build pkg-config \
            libginac-dev libcln-dev libflint-dev libeigen3-dev \
            libfmt-dev libcli11-dev nlohmann-json3-dev libpugixml-dev
      - uses: actions/checkout@v4
      - name: Build and install derivcheck
        run: |
          git clone --quiet "$DERIVCHECK_GIT" /tmp/derivcheck
          git -C /tmp/derivcheck checkout --quiet "$DERIVCHECK_REF"
          cmake -S /tmp/derivcheck -B /tmp/derivcheck/build -G Ninja \
            -DCMAKE_BUILD_TYPE=Release -DDERIVCHECK_BUILD_TESTS=OFF
          cmake --build /tmp/derivcheck/build --target derivcheck -j2
          cmake --install /tmp/derivcheck/build --prefix /opt/derivcheck
      - name: Configure and build
        run: |
          cmake -S . -B build -G Ninja -DCMAKE_PREFIX_PATH=/opt/derivcheck
          cmake --build build
      - name: Prove the derivations
        run: ctest --test-dir build --output-on-failure --output-junit ctest-junit.xml
      - name: LaTeX fragments
        if: always()
        # Exit 1 (some block not met) still writes the fragments; the tests above report it.
        run: /opt/derivcheck/bin/derivcheck latex derivations/ -o tex/ || [ $? -eq 1 ]
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: derivations
          path: |
            tex/
            build/ctest-junit.xml
            build/derivcheck-junit/
