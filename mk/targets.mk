# SPDX-License-Identifier: MIT
# User-facing goals. run and test depend on deps so a fresh Debian 12 machine needs nothing else.
.PHONY: all deps deps-cross test tests run cross cross-test portable-tests check budget \
        timing-report clean

all: $(CORE_LIB) $(BACKEND_LIB) $(ALL_PROGRAM_BINS) $(ALL_SUITE_BINS)

deps:
	@bash tools/deps.sh host

deps-cross:
	@bash tools/deps.sh cross

tests: $(ALL_SUITE_BINS)

test: deps
	@$(MAKE) --no-print-directory tests
	@bash test/run_tests.sh "" $(ALL_SUITE_BINS)

run: deps
	@$(MAKE) --no-print-directory $(BUILD)/kestrel
	$(BUILD)/kestrel --mavlink fake --camera fake --duration-s 10 --timing

cross: deps-cross
	@$(MAKE) --no-print-directory TARGET=$(ARCH) build/$(ARCH)/kestrel
	@file build/$(ARCH)/kestrel

portable-tests: $(PORTABLE_SUITE_BINS)

cross-test: deps-cross
	@$(MAKE) --no-print-directory TARGET=$(ARCH) portable-tests
	@$(MAKE) --no-print-directory TARGET=$(ARCH) run-portable-tests

.PHONY: run-portable-tests
run-portable-tests:
	@bash test/run_tests.sh "$(EMULATOR)" $(PORTABLE_SUITE_BINS)

clean:
	rm -rf build
