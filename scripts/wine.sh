#!/usr/bin/env bash
# Runs a win64 program under Wine (Debian's wine64 8.0): `scripts/wine.sh prog.exe args...`.
# Also usable as CARGO_TARGET_X86_64_PC_WINDOWS_GNU_RUNNER.
#
# The Wine prefix is target/wine-prefix (WINEPREFIX overrides), created on first
# use. Into its system32 goes a stand-in bcryptprimitives.dll built from
# tests/wine/bcryptprimitives.c: Wine 8.0 lacks that DLL, which the Rust standard
# library imports (ProcessPrng) and every Windows 10+ has. The stand-in exists
# only in this test prefix; no FMU carries it.
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
WINE=${WINE:-$(command -v wine64 || command -v wine || echo /usr/lib/wine/wine64)}
if [ ! -x "$WINE" ] && ! command -v "$WINE" >/dev/null 2>&1; then
    echo "scripts/wine.sh: Wine not found (install Debian's wine64: \`sudo apt-get install -y wine64\`)" >&2
    exit 1
fi
export WINEPREFIX=${WINEPREFIX:-$ROOT/target/wine-prefix}
export WINEDEBUG=${WINEDEBUG:--all}
# No Mono / Gecko installer dialogs: nothing here needs .NET or a browser engine.
export WINEDLLOVERRIDES=${WINEDLLOVERRIDES:-mscoree,mshtml=}
STANDIN=$WINEPREFIX/drive_c/windows/system32/bcryptprimitives.dll
mkdir -p "$(dirname "$WINEPREFIX")"
(
    flock 9
    if [ ! -f "$WINEPREFIX/.heli-fmu-ready" ]; then
        "$WINE" wineboot --init >/dev/null 2>&1 || true
        "$(dirname "$WINE")/wineserver64" -w 2>/dev/null || wineserver -w 2>/dev/null || true
        x86_64-w64-mingw32-gcc -O2 -shared -s -o "$STANDIN" \
            "$ROOT/tests/wine/bcryptprimitives.c" "$ROOT/tests/wine/bcryptprimitives.def"
        touch "$WINEPREFIX/.heli-fmu-ready"
    fi
) 9>"$WINEPREFIX.lock"
exec "$WINE" "$@"
