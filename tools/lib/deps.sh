# Shared by tools/test and tools/demo: install the Debian packages a fresh Debian 12 machine lacks.
# Usage: cfik_install_packages pkg...   (installs only the missing ones; needs root or sudo)

cfik_missing_packages() {
  local pkg missing=()
  for pkg in "$@"; do
    if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q '^install ok installed$'; then
      missing+=("$pkg")
    fi
  done
  echo "${missing[@]:-}"
}

# apt-get update takes the package lists' lock, which DPkg::Lock::Timeout does not cover: retry
# (up to 10 min) while another apt (apt-daily on a freshly booted machine) holds it; any other
# failure is reported at once.
cfik_apt_update() {
  local i out
  for i in $(seq 1 40); do
    if out=$("$@" update -q 2>&1); then
      echo "$out"
      return 0
    fi
    if ! grep -q "Could not get lock" <<<"$out"; then
      echo "$out" >&2
      return 1
    fi
    echo "== the package lists are locked by another apt (attempt $i of 40): waiting 15 s" >&2
    sleep 15
  done
  echo "$out" >&2
  return 1
}

cfik_install_packages() {
  local missing
  missing=$(cfik_missing_packages "$@")
  [ -z "$missing" ] && return 0
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "error: need root (or sudo) to install: $missing" >&2; return 1; }
    # With a terminal sudo may ask for the password (it reads it from /dev/tty, so stdin may be
    # redirected); without one (CI, a service) it must not wait.
    if { : </dev/tty; } 2>/dev/null; then sudo=(sudo); else sudo=(sudo -n); fi
    "${sudo[@]}" true || { echo "error: need root (or sudo) to install: $missing" >&2; return 1; }
  fi
  # A freshly booted machine often runs apt-daily or unattended-upgrades: wait for the dpkg lock
  # (up to 10 min) instead of failing at once.
  local apt=(env DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=600)
  echo "== installing missing packages: $missing"
  # shellcheck disable=SC2086
  if ! "${sudo[@]}" "${apt[@]}" install -y -q --no-install-recommends $missing; then
    cfik_apt_update "${sudo[@]}" "${apt[@]}"
    # shellcheck disable=SC2086
    "${sudo[@]}" "${apt[@]}" install -y -q --no-install-recommends $missing
  fi
}

# The build and test toolchain every command needs.
CFIK_BUILD_PACKAGES=(cmake ninja-build g++ make pkg-config python3 python3-yaml python3-jinja2
  libeigen3-dev googletest libgtest-dev libgmock-dev libbenchmark-dev liborocos-kdl-dev libyaml-cpp-dev
  clang libclang-rt-14-dev python3-can can-utils)
