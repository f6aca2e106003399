# fsdyn: the commands a newcomer runs. `make demo` and `make test` each do the whole setup themselves.
#   make deps      install missing Debian packages (idempotent; needs root or sudo)
#   make build     configure and build everything (Release) into build/release
#   make test      deps + build + the tests CI runs (unit, fast validation, integration)
#   make demo      deps + build + start fsdynd on a fresh SQLite file, run a seed case end to end, print its summary
#   make validate  the long physics validation (label `long`)
#   make bench     the benchmarks, each printing its figure and ratio to its anchor
#   make loadtest  50 clients for 60 s against a real fsdynd: p99 GetRun latency, resident memory, errors
#   make fuzz      deps-fuzz + the libFuzzer targets (clang) for FUZZ_SECONDS each, in build/fuzz
#   make web       rebuild the web page's bundle (server/web/dist/, committed) from server/web/src with npm
#   make test-sanitize  the unit, validation and integration tests under ASan + UBSan, in build/sanitize
#   make install   fsdynd, fsdyn, the systemd unit, the config and the bash completion under PREFIX (DESTDIR too)
#   make package   the Debian package of the same files (cpack -G DEB), in build/release

BUILD_DIR ?= build/release
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

# Build and test dependencies (README.md says why each is here).
DEB_PACKAGES := build-essential cmake pkg-config \
  libgrpc++-dev protobuf-compiler-grpc libprotobuf-dev protobuf-compiler \
  libeigen3-dev libsqlite3-dev sqlite3 \
  libcpp-httplib-dev nlohmann-json3-dev libcli11-dev libspdlog-dev libfmt-dev \
  libgtest-dev libgmock-dev libbenchmark-dev libssl-dev openssl \
  python3 python3-grpcio python3-protobuf \
  calculix-ccx \
  libcairo2-dev libhdf5-dev hdf5-tools \
  postgresql-15 libpq-dev \
  slurmctld slurmd slurm-client \
  chromium chromium-driver python3-selenium python3-numpy python3-venv python3-setuptools python3-wheel python3-matplotlib

# Only `make fuzz` needs these (libFuzzer ships with clang's runtime libraries), so `make test` does not.
FUZZ_PACKAGES := clang libclang-rt-dev
FUZZ_DIR ?= build/fuzz
FUZZ_SECONDS ?= 60
SANITIZE_DIR ?= build/sanitize

SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: deps deps-fuzz build test demo validate bench loadtest fuzz test-sanitize clean format web install package

deps:
	@missing=$$(for p in $(DEB_PACKAGES); do dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q '^install ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "make deps: installing $$missing"; \
	  $(SUDO) apt-get update -qq && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq --no-install-recommends $$missing; \
	else echo "make deps: all packages present"; fi

deps-fuzz:
	@missing=$$(for p in $(FUZZ_PACKAGES); do dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q '^install ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "make deps-fuzz: installing $$missing"; \
	  $(SUDO) apt-get update -qq && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq --no-install-recommends $$missing; \
	else echo "make deps-fuzz: all packages present"; fi

$(BUILD_DIR)/CMakeCache.txt:
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: deps $(BUILD_DIR)/CMakeCache.txt
	cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	cd $(BUILD_DIR) && OMP_WAIT_POLICY=PASSIVE ctest -L 'unit|validation|integration' --output-on-failure -j 2 --timeout 600

# `make install PREFIX=/usr DESTDIR=pkgroot` stages; PREFIX=/usr puts the config in /etc (deploy/CMakeLists.txt).
PREFIX ?= /usr/local
install: build
	DESTDIR=$(DESTDIR) cmake --install $(BUILD_DIR) --prefix $(PREFIX)

package: build
	cd $(BUILD_DIR) && cpack -G DEB

demo: build
	@bash deploy/demo.sh $(BUILD_DIR)

validate: build
	cd $(BUILD_DIR) && OMP_WAIT_POLICY=PASSIVE ctest -L long --output-on-failure --timeout 3600

bench: build
	cmake --build $(BUILD_DIR) -j $(JOBS) --target benches
	@bash bench/run_all.sh $(BUILD_DIR)

# The web page's bundle (server/web/dist/, committed; docs/web.md): npm ci installs the versions pinned in
# server/web/package-lock.json (uPlot, esbuild), build.mjs bundles. Needs node and npm; `make test` does not.
web:
	cd server/web && npm ci --no-audit --no-fund && node build.mjs

format:
	git ls-files '*.h' '*.cc' | xargs clang-format -i

clean:
	rm -rf build

loadtest: build
	cd $(BUILD_DIR) && ctest -L load --output-on-failure -V --timeout 600

# Each fuzzer runs FUZZ_SECONDS on its seed corpus (copied, so that the repository's stays small); a crash is
# written to fuzz/regressions/<target>/ for a regression test (tests/security/fuzz_regression_test.cc).
fuzz: deps deps-fuzz
	cmake -S . -B $(FUZZ_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DFSDYN_BUILD_FUZZ=ON \
	  -DFSDYN_SOLVERS=rig -DFSDYN_BUILD_TESTS=OFF -DFSDYN_BUILD_BENCH=OFF
	cmake --build $(FUZZ_DIR) -j $(JOBS) --target fuzz_case_file fuzz_spec_json fuzz_http_request
	@set -e; failed=""; for t in case_file spec_json http_request; do \
	  mkdir -p $(FUZZ_DIR)/corpus/$$t fuzz/regressions/$$t; cp -n fuzz/corpus/$$t/* $(FUZZ_DIR)/corpus/$$t/ 2>/dev/null || true; \
	  echo "make fuzz: fuzz_$$t for $(FUZZ_SECONDS) s"; \
	  rc=0; FSDYN_FUZZ_TOLERATE_KNOWN=1 ASAN_OPTIONS=detect_leaks=1 $(FUZZ_DIR)/fuzz/fuzz_$$t -max_total_time=$(FUZZ_SECONDS) -timeout=10 \
	    -rss_limit_mb=2048 -artifact_prefix=fuzz/regressions/$$t/ -print_final_stats=1 $(FUZZ_DIR)/corpus/$$t \
	    > $(FUZZ_DIR)/fuzz_$$t.log 2>&1 || rc=$$?; \
	  grep -E '^(#[0-9]+ +DONE|stat::number_of_executed_units|stat::peak_rss_mb|==[0-9]+==ERROR|SUMMARY)' $(FUZZ_DIR)/fuzz_$$t.log || true; \
	  if [ $$rc -ne 0 ]; then tail -40 $(FUZZ_DIR)/fuzz_$$t.log; echo "make fuzz: fuzz_$$t found a crash (see fuzz/regressions/$$t/)"; failed="$$failed $$t"; fi; \
	done; \
	if [ -n "$$failed" ]; then echo "make fuzz: crashes in:$$failed"; exit 1; fi

# The suite under AddressSanitizer and UndefinedBehaviorSanitizer: a full build of its own at -O1 -g1 (line
# numbers in reports, faster to compile than -O2 -g; about 30 CPU-minutes), then the tests (slower under ASan).
test-sanitize: deps
	cmake -S . -B $(SANITIZE_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" \
	  "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1" -DFSDYN_SANITIZE=ON -DFSDYN_BUILD_BENCH=OFF $(CMAKE_FLAGS)
	cmake --build $(SANITIZE_DIR) -j $(JOBS)
	cd $(SANITIZE_DIR) && OMP_WAIT_POLICY=PASSIVE ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan_suppressions.txt \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ctest -L 'unit|validation|integration' --output-on-failure -j 2 --timeout 1800

