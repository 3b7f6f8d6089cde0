# Re-proves every derivation in derivations/ on each push (GitLab CI). Set DERIVCHECK_GIT to the
# URL of the derivcheck repository and DERIVCHECK_REF to a tag or commit.
derivations:
  image: debian:bookworm
  variables:
    DERIVCHECK_GIT: https://example.invalid/derivcheck.git   # replace
    DERIVCHECK_REF: main                                     # better: a tag or commit
  before_script:
    - apt-get update -qq
    - apt-get install -y -qq --no-install-recommends ca-certificates git
        build-essential cmake ninja-build pkg-config
        libginac-dev libcln-dev libflint-dev libeigen3-dev
        libfmt-dev libcli11-dev nlohmann-json3-dev libpugixml-dev
    - git clone --quiet "$DERIVCHECK_GIT" /tmp/derivcheck
    - git -C /tmp/derivcheck checkout --quiet "$DERIVCHECK_REF"
    - cmake -S /tmp/derivcheck -B /tmp/derivcheck/build -G Ninja
        -DCMAKE_BUILD_TYPE=Release -DDERIVCHECK_BUILD_TESTS=OFF
    - cmake --build /tmp/derivcheck/build --target derivcheck -j2
    - cmake --install /tmp/derivcheck/build --prefix /opt/derivcheck
  script:
    - cmake -S . -B build -G Ninja -DCMAKE_PREFIX_PATH=/opt/derivcheck
    - cmake --build build
    - ctest --test-dir build --output-on-failure --output-junit ctest-junit.xml
  after_script:
    # Runs after a failure too. Exit 1 (some block not met) still writes the fragments.
    - /opt/derivcheck/bin/derivcheck latex derivations/ -o tex/ || [ $? -eq 1 ]
  artifacts:
    when: always
    paths: [tex/, build/ctest-junit.xml]
    reports:
      # One testcase per block, with the failing step's line: GitLab's test view.
      junit: build/derivcheck-junit/*.xml
