# fsdyn: the commands a newcomer runs. `make demo` and `make test` each do the whole setup themselves.
#   make deps      install missing Debian packages (idempotent; needs root or sudo)
#   make build     configure and build everything (Release) into build/release
#   make test      deps + build + the tests CI runs (unit, fast validation, integration)
#   make demo      deps + build + start fsdynd on a fresh SQLite file, run a seed case end to end, print its summary
#   make validate  the long physics validation (label `long`)
#   make bench     the benchmarks, each printing its figure and ratio to its anchor

BUILD_DIR ?= build/release
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

# Build and test dependencies (README.md says why each is here).
DEB_PACKAGES := build-essential cmake pkg-config \
  libgrpc++-dev protobuf-compiler-grpc libprotobuf-dev protobuf-compiler \
  libeigen3-dev libsqlite3-dev sqlite3 \
  libcpp-httplib-dev nlohmann-json3-dev libcli11-dev libspdlog-dev libfmt-dev \
  libgtest-dev libgmock-dev libbenchmark-dev \
  python3 python3-grpcio python3-protobuf \
  calculix-ccx

SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: deps build test demo validate bench clean format

deps:
	@missing=$$(for p in $(DEB_PACKAGES); do dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q '^install ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "make deps: installing $$missing"; \
	  $(SUDO) apt-get update -qq && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq --no-install-recommends $$missing; \
	else echo "make deps: all packages present"; fi

$(BUILD_DIR)/CMakeCache.txt:
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: deps $(BUILD_DIR)/CMakeCache.txt
	cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	cd $(BUILD_DIR) && OMP_WAIT_POLICY=PASSIVE ctest -L 'unit|validation|integration' --output-on-failure -j 2 --timeout 600

demo: build
	@bash deploy/demo.sh $(BUILD_DIR)

validate: build
	cd $(BUILD_DIR) && OMP_WAIT_POLICY=PASSIVE ctest -L long --output-on-failure --timeout 3600

bench: build
	@bash bench/run_all.sh $(BUILD_DIR)

format:
	git ls-files '*.h' '*.cc' | xargs clang-format -i

clean:
	rm -rf build
