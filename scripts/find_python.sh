#!/usr/bin/env bash
# Print the path of a Python interpreter of version $1 (e.g. 3.12): `pythonX.Y` on PATH if it runs,
# else one that pyenv has installed (its shims refuse versions that are not selected). Fails with a
# message naming what to install if there is none.
set -euo pipefail
want="$1"
if command -v "python$want" >/dev/null 2>&1 && "python$want" -c '' >/dev/null 2>&1; then
    command -v "python$want"; exit 0
fi
root="$(pyenv root 2>/dev/null || echo "$HOME/.pyenv")"
for candidate in "$root"/versions/"$want"*/bin/python"$want"; do
    if [ -x "$candidate" ] && "$candidate" -c '' >/dev/null 2>&1; then echo "$candidate"; exit 0; fi
done
echo "find_python.sh: no Python $want found (neither python$want on PATH nor in pyenv); install Python $want" >&2
exit 1
