# The two user-facing targets are `make demo` and `make test`; the rest are helpers.
BUILD_DIR ?= build
JOBS ?= 2
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=RelWithDebInfo

.PHONY: demo test test-long deps configure build bench package fuzz clean

demo: build
	./scripts/demo

# Tests labelled `long` (the simulator's 20-seed behaviour runs) are left to `make test-long`.
test: build
	cd $(BUILD_DIR) && ctest -j$(JOBS) --output-on-failure --timeout 300 -LE long

test-long: build
	cd $(BUILD_DIR) && ctest -j$(JOBS) --output-on-failure --timeout 3600 -L long

deps:
	./scripts/install-deps

configure: deps
	cmake -S . -B $(BUILD_DIR) $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD_DIR) -j$(JOBS)

bench: build
	./scripts/run-bench

# The Debian package build/coopnav_<version>_<arch>.deb (docs/deployment.md).
package: configure
	cmake --build $(BUILD_DIR) -j$(JOBS) --target coopnavd coopnav
	cd $(BUILD_DIR) && cpack -G DEB

# libFuzzer harnesses in a separate clang build (build-fuzz): FUZZ_TIME seconds per harness.
FUZZ_TIME ?= 600
fuzz: deps
	./scripts/fuzz --time $(FUZZ_TIME)

clean:
	rm -rf $(BUILD_DIR)
