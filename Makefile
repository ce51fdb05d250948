# The two commands a newcomer types after cloning:
#   make demo   install what is missing, build, run the main job on a bundled example
#   make test   install what is missing, build, run every test (normal and ASan+UBSan builds)
# Other targets: make build, make bench, make fuzz [FUZZ_TIME=60], make install PREFIX=/usr/local,
# make format, make clean.

# Debian packages the build, tests and benchmarks need.
PKGS = build-essential cmake pkg-config liblapacke-dev libopenblas-dev libfftw3-dev \
       libgsl-dev libfyaml-dev libsndfile1-dev libmatio-dev libplplot-dev \
       plplot-driver-cairo libcriterion-dev libxml2-utils chromium \
       libsuitesparse-dev libarpack2-dev libsqlite3-dev libopenmpi-dev openmpi-bin \
       python3-numpy python3-scipy python3-pytest libfast-float-dev libfmt-dev nettle-dev
BENCH_PKGS = python3-scipy python3-numpy python3-pandas octave octave-signal
# libFuzzer comes with clang's runtime libraries.
FUZZ_PKGS = clang-14 libclang-rt-14-dev
FUZZ_CC ?= clang-14
FUZZ_CXX ?= clang++-14
# Seconds of fuzzing per target for `make fuzz` (docs/fuzzing.md).
FUZZ_TIME ?= 60
FUZZ_TARGETS = model_yaml record_at2 record_esm record_smc record_text signal_csv signal_uff \
               signal_mat signal_wav design_spectrum load_table machine_yaml design_table \
               matrix_market batch_manifest route_yaml
JOBS ?= 2
PREFIX ?= /usr/local
# Sub-makes (cmake's) would print "Entering directory" lines between the results.
MAKEFLAGS += --no-print-directory

.PHONY: all demo test build build-asan build-fuzz fuzz deps bench-deps bench install format clean

all: build

# Install only what is absent; run apt-get update once, and only when something is missing.
deps:
	@missing=""; for p in $(PKGS) $(EXTRA_PKGS); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q 'install ok installed' \
	    || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  echo "vibra: installing Debian packages:$$missing"; \
	  if [ "$$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi; \
	  $$SUDO apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq --no-install-recommends $$missing \
	    >/dev/null || { echo "vibra: apt-get install failed"; exit 1; }; \
	fi

bench-deps:
	@$(MAKE) --no-print-directory deps EXTRA_PKGS="$(BENCH_PKGS)"

build: deps
	@cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
	@cmake --build build -j$(JOBS)

build-asan: deps
	@cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DVIBRA_SANITIZE=ON -DVIBRA_BENCH=OFF >/dev/null
	@cmake --build build-asan -j$(JOBS)

# The demo prints results only: the build goes to build/build.log (its tail is
# shown if it fails), then each step says what it shows.
demo: deps
	@cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
	@echo "vibra: building (log: build/build.log)"
	@cmake --build build -j$(JOBS) >build/build.log 2>&1 || \
	  { tail -n 30 build/build.log; echo "vibra: the build failed; full log: build/build.log"; exit 1; }
	@echo; echo "== natural frequencies and mode shapes: examples/three-storey.yaml =="
	@./build/vibra modes examples/three-storey.yaml --plot build/modes.svg
	@./build/vibra report examples/three-storey.yaml --spectrum examples/design-spectrum.csv \
	  -o build/report.html
	@echo; echo "mode shapes: $(CURDIR)/build/modes.svg"
	@echo "report:      $(CURDIR)/build/report.html"
	@sh examples/make-signal.sh build/example-signal.csv
	@echo; echo "== diagnosis of a synthetic machine signal (1480 rpm, outer-race defect) =="
	@./build/vibra analyze build/example-signal.csv --rpm 1480 \
	  --bearing-geometry n=9,d=0.3126,D=1.537,angle=0 --plot build/analyze.svg
	@echo; echo "diagnosis:   $(CURDIR)/build/analyze.svg"

test: build build-asan
	cd build && ctest --output-on-failure -j$(JOBS)
	cd build-asan && ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ctest --output-on-failure -j$(JOBS)

# libFuzzer binaries (clang, ASan + UBSan) in build-fuzz/; the tracked corpus is
# read, new inputs go to build-fuzz/corpus/<target>, findings to build-fuzz/findings/.
build-fuzz: deps
	@$(MAKE) --no-print-directory deps EXTRA_PKGS="$(FUZZ_PKGS)"
	@CC=$(FUZZ_CC) CXX=$(FUZZ_CXX) cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVIBRA_FUZZ=ON \
	  -DVIBRA_TESTS=OFF -DVIBRA_BENCH=OFF -DVIBRA_WITH_PLOT=OFF >/dev/null
	@cmake --build build-fuzz -j$(JOBS)

fuzz: build-fuzz
	@mkdir -p build-fuzz/findings; status=0; \
	for t in $(FUZZ_TARGETS); do \
	  mkdir -p build-fuzz/corpus/$$t; \
	  dict=; [ -f tests/fuzz/$$t.dict ] && dict=-dict=tests/fuzz/$$t.dict; \
	  echo "fuzz: $$t for $(FUZZ_TIME) s"; \
	  OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 ./build-fuzz/fuzz_$$t -max_total_time=$(FUZZ_TIME) \
	    -timeout=10 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 $$dict \
	    -artifact_prefix=build-fuzz/findings/$$t- build-fuzz/corpus/$$t tests/fuzz/corpus/$$t \
	    $$( [ -d tests/fuzz/regress/$$t ] && echo tests/fuzz/regress/$$t ) \
	    2>build-fuzz/fuzz-$$t.log || { status=1; echo "fuzz: $$t found something:"; \
	    grep -E 'ERROR|runtime error|fuzz: ' build-fuzz/fuzz-$$t.log | head -5; }; \
	done; \
	ls build-fuzz/findings; exit $$status

bench: build bench-deps
	sh bench/run_bench.sh build

install: build
	cmake --install build --prefix $(PREFIX)

format:
	clang-format -i include/vibra/*.h include/vibra/*/*.h src/*/*.c src/*/*.h cli/*.c cli/*.h \
	  tests/*.c tests/*.h tests/*/*.c bench/*.c 2>/dev/null || true

clean:
	rm -rf build build-asan build-fuzz
