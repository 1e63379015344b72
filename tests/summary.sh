#!/bin/sh
# Final line of make test: the sum of every suite's counts in build/test-summary.
awk '{ p += $1; f += $2 } END { printf "total: %d passed, %d failed\n", p, f; exit (f > 0) }' build/test-summary
