#!/usr/bin/env bash
# Every normative behaviour of openapi.yaml carries an id (`x-req:
# R-AREA-NNN`, or a list of them); this check fails when an id is not
# cited by at least one test under tests/ (a comment naming the id, or a
# range "R-AREA-001..003" that covers it). Prints the uncited ids and a
# "total: N passed, N failed" line (one check per id).
set -euo pipefail
cd "$(dirname "$0")/.."

spec=${1:-openapi.yaml}
ids=$(grep -oE 'x-req: *(\[[^]]*\]|R-[A-Z]+-[0-9]{3})' "$spec" |
    grep -oE 'R-[A-Z]+-[0-9]{3}' | sort -u)
# citations: single ids, and ranges expanded to every id they cover
cited=$(
    grep -rhoE 'R-[A-Z]+-[0-9]{3}(\.\.[0-9]{3})?' tests/ \
        --include='*.c' --include='*.h' --include='*.mjs' --include='*.sh' \
        --include='*.js' --exclude-dir=node_modules |
        while IFS= read -r c; do
            if [[ $c == *..* ]]; then
                area=${c%-*}
                nums=${c##*-}
                lo=$((10#${nums%..*}))
                hi=$((10#${nums#*..}))
                for ((k = lo; k <= hi; k++)); do
                    printf '%s-%03d\n' "$area" "$k"
                done
            else
                printf '%s\n' "$c"
            fi
        done | sort -u
)
passed=0
failed=0
for id in $ids; do
    if grep -qxF "$id" <<<"$cited"; then
        passed=$((passed + 1))
    else
        echo "check-xreq: $id ($spec) is cited by no test"
        failed=$((failed + 1))
    fi
done
echo "check-xreq: total: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
