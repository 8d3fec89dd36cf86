#!/usr/bin/env bash
# Installs the Debian 12 packages of scripts/debian-packages.txt that are missing.
# Does nothing (and needs no network) when all are present.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
mapfile -t wanted < <(grep -vE '^\s*(#|$)' "$here/debian-packages.txt")
missing=()
for pkg in "${wanted[@]}"; do
  status="$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)"
  [[ "$status" == "install ok installed" ]] || missing+=("$pkg")
done
# The page's npm packages (three.js; puppeteer-core for its test), pinned by web/package-lock.json,
# from the npm registry when they are missing; npm from Debian if there is none.
install_web_packages() {
  [[ -d "$here/../web/node_modules/three" && -d "$here/../web/node_modules/puppeteer-core" ]] && return 0
  if ! command -v npm >/dev/null; then
    local s=(); [[ "$(id -u)" != 0 ]] && s=(sudo)
    DEBIAN_FRONTEND=noninteractive "${s[@]}" apt-get install -y --no-install-recommends npm
  fi
  echo "setup: npm ci in web/" >&2
  (cd "$here/../web" && npm ci --no-audit --no-fund)
}
if ((${#missing[@]} == 0)); then
  install_web_packages
  exit 0
fi
echo "setup: installing ${#missing[@]} missing Debian packages: ${missing[*]}" >&2
sudo_cmd=()
if [[ "$(id -u)" != 0 ]]; then sudo_cmd=(sudo); fi
"${sudo_cmd[@]}" apt-get update
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
install_web_packages
