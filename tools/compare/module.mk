# tools/compare/: paper versus corrected guidance on the whole scenario suite, one command.
# `make compare` flies the suite for both profiles and every tracking scenario over 20 seeds,
# and writes docs/paper-vs-corrected.md.
.PHONY: compare
compare: build/host/kestrel-sim
	/usr/bin/python3 tools/compare/compare.py --sim build/host/kestrel-sim --scenarios sim/scenarios \
	  --work build/compare --doc docs/paper-vs-corrected.md --seeds 20
