#!/usr/bin/env bash
# setup_botorch.sh SRC VENV [EXPORT]
#
# Makes BoTorch importable on Debian 12 without network: Debian's own packages
# give torch and the compiled dependencies, the pure-Python packages come from
# git sources exported at pinned tags (no pip, no build step).
#
# What is pinned, and why:
#   botorch         v0.9.5   a release whose requirements Debian 12's
#                            python3-torch 1.13.1 meets (torch>=1.13.1), with
#                            LogExpectedImprovement (new in 0.9), and with the
#                            defaults the suite's runner documents (no default
#                            outcome transform: the runner passes Standardize).
#                            v0.10.0..v0.11.3 also still say torch>=1.13.1;
#                            v0.12.0 and later need torch>=2.0.1.  It pins:
#   gpytorch        v1.11    (botorch 0.9.5: gpytorch==1.11)
#   linear_operator v0.5.1   (botorch 0.9.5: linear_operator==0.5.1)
#   jaxtyping       v0.2.25  (linear_operator: jaxtyping>=0.2.9) release of the
#                            same month as botorch 0.9.5; works on Python 3.11,
#                            imports without jax, and accepts typeguard 2.x
#   typeguard       2.13.3   (linear_operator: typeguard~=2.13.3)
#   pyro-ppl        1.8.6    (botorch: pyro-ppl>=1.8.4); the last 1.8.x: 1.9
#                            needs torch>=2.0
#   pyro-api        0.1.2    (pyro: pyro-api>=0.1.1)
#   opt_einsum      v3.3.0   (pyro: opt_einsum>=2.3.2)
# From Debian (checked, not installed, by this script):
#   apt-get install -y python3-torch python3-scipy python3-numpy \
#       python3-multipledispatch python3-tqdm python3-sklearn python3-typing-extensions
# Note: Debian's torch 1.13.1 reports torch.__version__ == "1.13.0a0"; none of
# the packages above checks the torch version at import, only their setup.py
# would, and that is not run.
#
# How: VENV is created with --system-site-packages (so it sees Debian's torch);
# each package directory is exported with `git archive` into EXPORT/<name>
# (default: the folder beside VENV, named botorch-src); version files that
# setuptools_scm/versioneer would have generated are written there, and so is
# a minimal <dist>-<version>.dist-info (jaxtyping reads its own version through
# importlib.metadata at import); a .pth file in VENV's site-packages lists
# each EXPORT/<name>.  Running it again redoes everything (idempotent).
#
# SRC layout: a folder with one git repository (bare mirror or clone) per
# package, found as any of  SRC/<owner>+<name>/repo, SRC/<owner>+<name>,
# SRC/<name>, where <owner>+<name> is e.g. pytorch+botorch and <name> the
# GitHub repository name (botorch, gpytorch, linear_operator, jaxtyping,
# typeguard, pyro, pyro-api, opt_einsum).
#
# Example:  bench/bo/setup_botorch.sh /work/.mirror /work/ext/botorch-venv
set -euo pipefail

if [[ $# -lt 2 || $# -gt 3 ]]; then
  sed -n '2,45p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
fi
SRC=$(realpath "$1")
VENV=$(realpath -m "$2")
EXPORT=$(realpath -m "${3:-$(dirname "$VENV")/botorch-src}")
PY=/usr/bin/python3

# dist name | owner+repo | tag | version | package path inside the repository
PINS="
botorch|pytorch+botorch|v0.9.5|0.9.5|botorch
gpytorch|cornellius-gp+gpytorch|v1.11|1.11|gpytorch
linear_operator|cornellius-gp+linear_operator|v0.5.1|0.5.1|linear_operator
jaxtyping|patrick-kidger+jaxtyping|v0.2.25|0.2.25|jaxtyping
typeguard|agronholm+typeguard|2.13.3|2.13.3|src/typeguard
pyro-ppl|pyro-ppl+pyro|1.8.6|1.8.6|pyro
pyro-api|pyro-ppl+pyro-api|0.1.2|0.1.2|pyroapi
opt_einsum|dgasmith+opt_einsum|v3.3.0|3.3.0|opt_einsum
"

git_() { git -c safe.directory='*' "$@"; }

# Debian packages first: the venv would hide nothing, but fail late.
if ! "$PY" -c 'import torch, scipy, numpy, multipledispatch, tqdm, sklearn, typing_extensions' 2>/dev/null; then
  echo "missing Debian packages; run as root:" >&2
  echo "  apt-get install -y python3-torch python3-scipy python3-numpy python3-multipledispatch python3-tqdm python3-sklearn python3-typing-extensions" >&2
  exit 1
fi

find_repo() { # owner+repo tag -> path of a git repository holding tag
  local full=$1 tag=$2 name=${1#*+} p
  for p in "$SRC/$full/repo" "$SRC/$full" "$SRC/$name" "$SRC/$name/repo"; do
    if [[ -d $p ]] && git_ -C "$p" rev-parse -q --verify "$tag^{commit}" >/dev/null 2>&1; then
      echo "$p"
      return 0
    fi
  done
  echo "no repository with tag $tag for $full under $SRC (tried $full/repo, $full, $name)" >&2
  return 1
}

[[ -x $VENV/bin/python ]] || "$PY" -m venv --system-site-packages "$VENV"
SITE=$("$VENV/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')
mkdir -p "$EXPORT"
PTH_LINES=()

while IFS='|' read -r dist full tag version pkg; do
  [[ -n $dist ]] || continue
  repo=$(find_repo "$full" "$tag")
  commit=$(git_ -C "$repo" rev-parse "$tag^{commit}")
  dest=$EXPORT/$dist
  rm -rf "$dest"
  mkdir -p "$dest"
  licence=$(git_ -C "$repo" ls-tree --name-only "$tag" | grep -i '^licen[cs]e' || true)
  # shellcheck disable=SC2086  # licence: zero or more file names
  git_ -C "$repo" archive --format=tar "$tag" "$pkg" $licence | tar -x -C "$dest"
  root=$dest
  [[ $pkg == */* ]] && root=$dest/$(dirname "$pkg")
  pkgdir=$dest/$pkg
  case $dist in
    botorch | gpytorch | linear_operator) # setuptools_scm's version.py
      printf '# written by setup_botorch.sh (setuptools_scm would generate it)\n__version__ = version = "%s"\nversion_tuple = tuple(int(p) for p in version.split("."))\n' \
        "$version" >"$pkgdir/version.py" ;;
    opt_einsum) # versioneer's _version.py would ask git, which an export lacks
      printf '# written by setup_botorch.sh (versioneer would fill it in)\ndef get_versions():\n    return {"version": "%s", "full-revisionid": "%s", "dirty": False, "error": None, "date": None}\n' \
        "$version" "$commit" >"$pkgdir/_version.py" ;;
  esac
  di=$root/${dist//-/_}-$version.dist-info
  mkdir -p "$di"
  printf 'Metadata-Version: 2.1\nName: %s\nVersion: %s\nSummary: exported from git tag %s (%s) by setup_botorch.sh\n' \
    "$dist" "$version" "$tag" "$commit" >"$di/METADATA"
  echo setup_botorch.sh >"$di/INSTALLER"
  : >"$di/RECORD"
  PTH_LINES+=("$root")
  echo "$dist $version: $full@$tag ($commit) -> $root"
done <<<"$PINS"

printf '%s\n' "${PTH_LINES[@]}" >"$SITE/botorch-src.pth"
echo "wrote $SITE/botorch-src.pth"

"$VENV/bin/python" - <<'EOF'
import importlib.metadata as md
import botorch, gpytorch, linear_operator, pyro, torch
from botorch.acquisition import LogExpectedImprovement  # noqa: F401
for name, mod in [("botorch", botorch), ("gpytorch", gpytorch),
                  ("linear_operator", linear_operator), ("pyro-ppl", pyro), ("torch", torch)]:
    print(f"{name:16s} {mod.__version__:10s} {mod.__file__}")
for name in ["jaxtyping", "typeguard", "pyro-api", "opt_einsum"]:
    print(f"{name:16s} {md.version(name)}")
EOF
