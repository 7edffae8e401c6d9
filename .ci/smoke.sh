#!/usr/bin/env bash
# CI, second part: build a wheel, install it into a fresh virtual environment, and use the
# installed tool from a folder outside the clone (the wheel must work on its own).
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
shared="$(cd "$repo/.." && pwd)/shared/records/peer"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
python3 -m pip wheel -q --no-deps "$repo" -w "$work/wheel" >/dev/null
python3 -m venv "$work/venv"
"$work/venv/bin/python" -m pip install -q "$work"/wheel/*.whl
cd "$work"
srb="$work/venv/bin/srbdesign"
"$srb" --version
if "$work/venv/bin/python" -c "import numba" 2>/dev/null; then echo "numba is installed" >&2; exit 1; fi
n=$("$srb" records list --json | "$work/venv/bin/python" -c "import json,sys; print(len(json.load(sys.stdin)['records']))")
[ "$n" = 66 ] || { echo "records list shows $n records, expected 66" >&2; exit 1; }
"$srb" size --pga 0.4 --target 0.1 --json > size.json
if [ -d "$shared" ]; then
    # exit 1 is a failing design (FF-24 exceeds the pass limit): what matters here is that the
    # installed tool found, read and verified both records
    "$srb" verify --records FF-7 FF-24 --records-dir "$shared" --json > verify.json || [ $? = 1 ]
    "$work/venv/bin/python" -c "import json; d = json.load(open('verify.json')); assert [r['id'] for r in d['records']] == ['FF-7', 'FF-24'], d"
    "$srb" run "$repo/configs/paper-design-example.yaml" --records-dir "$shared" --out "$work/run-out" --json > run.json
else
    echo "smoke: $shared not found: verify and run skipped" >&2
fi
# no C compiler: the build must still succeed and the Python kernel give the same beta
mkdir "$work/src"
git -C "$repo" archive HEAD | tar -x -C "$work/src"
CC=false CXX=false LDSHARED=false python3 -m pip wheel -q --no-deps "$work/src" -w "$work/wheel-nocc" >/dev/null
python3 -m venv "$work/venv-nocc"
"$work/venv-nocc/bin/python" -m pip install -q "$work"/wheel-nocc/*.whl
if unzip -l "$work"/wheel-nocc/*.whl | grep -q "_ckernel.*\.so"; then
    echo "smoke: the no-compiler wheel holds a compiled kernel" >&2; exit 1
fi
mkdir "$work/nocc" && cd "$work/nocc"
"$work/venv-nocc/bin/srbdesign" size --pga 0.4 --target 0.1 --json > size.json 2> size.err
grep -q "Python integrator kernel" size.err || { echo "smoke: no note about the slow kernel on stderr" >&2; cat size.err >&2; exit 1; }
"$work/venv/bin/python" - "$work/size.json" size.json <<'PY'
import json, sys
compiled, fallback = (json.load(open(p))["beta"] for p in sys.argv[1:])
assert compiled == fallback, (compiled, fallback)
print(f"smoke: without a compiler the Python kernel gives the same beta ({fallback})")
PY
echo "smoke: the installed wheel works outside the clone"
