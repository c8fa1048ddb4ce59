#!/usr/bin/env bash
# Usage: check_api_docs.sh PROJECT_SOURCE_DIR
# The API reference must stay complete: every function declared GRN_API in
# include/granular/*.h has to appear in docs/api.md written as `name(` (its
# prototype or a call). A declaration may wrap over several lines; it is read
# up to its ';' and the function is the grn_ identifier that comes before the
# first '('. Exported variables (no parameter list) are not functions and are
# skipped. Lists every function the reference lacks and fails.
set -euo pipefail

src="${1:?usage: check_api_docs.sh PROJECT_SOURCE_DIR}"
doc="$src/docs/api.md"
shopt -s nullglob
headers=("$src"/include/granular/*.h)
shopt -u nullglob

if [[ ! -f "$doc" ]]; then
    echo "FAILED: $doc not found" >&2
    exit 1
fi
if (( ${#headers[@]} == 0 )); then
    echo "FAILED: no headers in $src/include/granular" >&2
    exit 1
fi

# Collect each GRN_API declaration into one string, then print the name of
# the function it declares (nothing for a variable).
names=$(awk '
    function emit(text,    at) {
        at = match(text, /grn_[a-z0-9_]*[ \t]*\(/)
        if (at == 0)
            return
        text = substr(text, RSTART, RLENGTH)
        sub(/[ \t]*\($/, "", text)
        print text
    }
    /^[ \t]*#/ { next }
    !open && /^[ \t]*GRN_API[ \t]/ { open = 1; text = "" }
    open {
        text = text " " $0
        if (index($0, ";") > 0) { emit(text); open = 0 }
    }
' "${headers[@]}" | sort -u)

total=0
missing=()
while IFS= read -r name; do
    [[ -n "$name" ]] || continue
    total=$((total + 1))
    # `name(` not preceded by another identifier character.
    if ! grep -Eq "(^|[^A-Za-z0-9_])${name}\(" "$doc"; then
        missing+=("$name")
    fi
done <<< "$names"

if (( total == 0 )); then
    echo "FAILED: found no GRN_API functions in $src/include/granular" >&2
    exit 1
fi

if (( ${#missing[@]} > 0 )); then
    echo "FAILED: docs/api.md does not document ${#missing[@]} of $total public functions" \
         "(expected 'name(' for each):" >&2
    printf '  %s\n' "${missing[@]}" >&2
    exit 1
fi

echo "docs/api.md documents all $total public functions"
