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

cfik_install_packages() {
  local missing
  missing=$(cfik_missing_packages "$@")
  [ -z "$missing" ] && return 0
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "error: need root (or sudo) to install: $missing" >&2; return 1; }
    # At a terminal sudo may ask for the password; without one (CI, a pipe) it must not wait.
    if [ -t 0 ]; then sudo=(sudo); else sudo=(sudo -n); fi
    "${sudo[@]}" true || { echo "error: need root (or sudo) to install: $missing" >&2; return 1; }
  fi
  # A freshly booted machine often runs apt-daily or unattended-upgrades: wait for the dpkg lock
  # (up to 10 min) instead of failing at once.
  local apt=(env DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=600)
  echo "== installing missing packages: $missing"
  # shellcheck disable=SC2086
  if ! "${sudo[@]}" "${apt[@]}" install -y -q --no-install-recommends $missing; then
    "${sudo[@]}" "${apt[@]}" update -q
    # shellcheck disable=SC2086
    "${sudo[@]}" "${apt[@]}" install -y -q --no-install-recommends $missing
  fi
}

# The build and test toolchain every command needs.
CFIK_BUILD_PACKAGES=(cmake ninja-build g++ make pkg-config python3 python3-yaml python3-jinja2
  libeigen3-dev googletest libgtest-dev libgmock-dev libbenchmark-dev liborocos-kdl-dev libyaml-cpp-dev
  clang libclang-rt-14-dev python3-can can-utils)
