#!/usr/bin/env bash
# The key reference in cases/README.md must equal what the parser prints.
set -euo pipefail
exe=$1 readme=$2
diff <("$exe" keys) <(sed -n '/<!-- keys -->/,/<!-- \/keys -->/p' "$readme" | sed '1d;$d')
