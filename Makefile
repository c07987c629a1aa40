# rhap: two commands on a fresh Debian 12 machine.
#   make run    install missing Debian packages, build (Release), run the main demo
#   make test   install missing Debian packages, build, run the unit and integration tests
# Other targets: build, test-asan (ASan+UBSan unit tests), install-check, bench, format, clean.

BUILD    ?= build
ASAN     ?= build-asan
JOBS     ?= $(shell nproc)
PREFIX   ?= $(CURDIR)/$(BUILD)/install
CMAKE_FLAGS ?=

# Debian packages the build, the tests and the benchmarks need.
DEB_PACKAGES = build-essential cmake pkg-config libeigen3-dev libomp-dev libopencv-dev \
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev \
  liburdfdom-dev libceres-dev \
  python3 python3-numpy python3-scipy

SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
RHAP := $(BUILD)/bin/rhap

.PHONY: all deps configure build run demo test test-asan install-check bench format clean

all: build

# Installs only what is missing (dpkg-query), so a prepared machine does not touch apt at all.
deps:
	@missing=$$(for p in $(DEB_PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "rhap: installing Debian packages:" $$missing; \
	  $(SUDO) apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq --no-install-recommends $$missing; \
	fi

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

configure: deps $(BUILD)/CMakeCache.txt

build: configure
	cmake --build $(BUILD) -j $(JOBS)

run: build
	mkdir -p out
	$(RHAP) sim --all --method all --seeds 3 --html out/replay.html
	@echo "replay: out/replay.html (open it in a browser)"

demo: build
	$(RHAP) demo --out out

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

test-asan: deps
	cmake -S . -B $(ASAN) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRHAP_SANITIZE=ON -DRHAP_BUILD_BENCH=OFF
	cmake --build $(ASAN) -j $(JOBS) --target rhap_tests
	ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 $(ASAN)/tests/rhap_tests --gtest_brief=1

# Installs the library and builds a consumer project against the exported rhap::rhap target.
install-check: build
	cmake --install $(BUILD) --prefix $(PREFIX) > /dev/null
	cmake -S tests/cmake_export -B $(BUILD)/consumer -DCMAKE_PREFIX_PATH=$(PREFIX)
	cmake --build $(BUILD)/consumer -j $(JOBS)
	$(BUILD)/consumer/rhap_consumer

bench: build
	$(RHAP) bench distance

format:
	clang-format -i $$(git ls-files '*.h' '*.cc')

clean:
	rm -rf $(BUILD) $(ASAN)
