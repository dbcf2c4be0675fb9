#!/usr/bin/env bash
# A real install of the Debian package into a fresh Debian 12 root: debootstrap (minbase)
# bookworm into a scratch directory, `apt-get install ./coopnav_*.deb` inside it (so Debian's
# own dependency resolution has to find every Depends entry in the archive, with nothing from
# the build machine), then check what the package did there: the `coopnav` system user and
# group exist, the service is neither enabled nor running, the installed daemon validates the
# installed configuration (as root and as the service user), `coopnav --help` runs; finally
# `apt-get purge` removes /etc/coopnav.
#
# Usage: chroot_install_test.sh SOURCE_DIR BUILD_DIR
# Exits 77 (ctest SKIP_RETURN_CODE) when not root or when the Debian mirror is unreachable.
# Downloads are cached in BUILD_DIR/chroot-cache (debootstrap's debs and apt's), so a rerun
# downloads only the package lists. Environment: COOPNAV_DEBIAN_MIRROR (default
# http://deb.debian.org/debian), COOPNAV_DEBIAN_SECURITY_MIRROR (default
# http://deb.debian.org/debian-security), COOPNAV_KEEP_CHROOT=1 leaves the root for a look.
set -euo pipefail
src=$1
build=$(cd "$2" && pwd)
mirror=${COOPNAV_DEBIAN_MIRROR:-http://deb.debian.org/debian}
security_mirror=${COOPNAV_DEBIAN_SECURITY_MIRROR:-http://deb.debian.org/debian-security}
start=$SECONDS
step() { echo "[$((SECONDS - start)) s] $*"; }

if [[ "$(id -u)" != 0 ]]; then
  echo "SKIP: debootstrap and chroot need root"
  exit 77
fi
for tool in debootstrap cpack chroot mount umount; do
  command -v "$tool" >/dev/null || { echo "FAIL: $tool not found (scripts/install-deps installs it)" >&2; exit 1; }
done
# The mirror must serve bookworm's Release file (bash's /dev/tcp: no curl or wget
# on a minimal machine; a TCP connect alone is not enough behind a proxy that answers for
# every address).
host_port=${mirror#*://}
mirror_path=/${host_port#*/}
[[ "$host_port" == */* ]] || mirror_path=
host_port=${host_port%%/*}
host=${host_port%%:*}
port=80
[[ "$host_port" == *:* ]] && port=${host_port##*:}
status=$(timeout 10 bash -c 'exec 3<>"/dev/tcp/$1/$2" &&
  printf "HEAD %s/dists/bookworm/Release HTTP/1.1\r\nHost: %s\r\nConnection: close\r\n\r\n" "$3" "$1" >&3 &&
  head -n 1 <&3' _ "$host" "$port" "${mirror_path%/}" 2>/dev/null | tr -d '\r') || true
if ! [[ "$status" =~ ^HTTP/[0-9.]+\ (200|30[1278]) ]]; then
  echo "SKIP: $mirror does not serve dists/bookworm/Release (no network?): '${status:-no answer}'"
  exit 77
fi

cache=$build/chroot-cache
mkdir -p "$cache/debootstrap" "$cache/apt"
tmp=$(mktemp -d /var/tmp/coopnav-chroot-test.XXXXXX)
root=$tmp/root

# Unmounts everything mounted below $root, deepest first; true when nothing is left mounted.
unmount_all() {
  local mounts m
  mounts=$(awk -v r="$root" '$2 == r || index($2, r "/") == 1 {print $2}' /proc/self/mounts | sort -r)
  for m in $mounts; do
    umount "$m" 2>/dev/null || umount -l "$m" 2>/dev/null || echo "cannot unmount $m" >&2
  done
  ! awk -v r="$root" '$2 == r || index($2, r "/") == 1 {found = 1} END {exit !found}' /proc/self/mounts
}
cleanup() {
  local rc=$?
  # Processes the test started inside the root (there should be none) would keep mounts busy.
  for p in /proc/[0-9]*; do
    [[ "$(readlink "$p/root" 2>/dev/null)" == "$root" ]] && kill -KILL "${p#/proc/}" 2>/dev/null
  done
  if unmount_all; then
    if [[ -n "${COOPNAV_KEEP_CHROOT:-}" ]]; then
      echo "kept $root"
    else
      # Never across a mount point (a leftover bind of the host's /dev would be emptied).
      rm -rf --one-file-system "$tmp"
    fi
  else
    echo "FAIL: mounts are left below $root; not deleting it" >&2
    rc=1
  fi
  exit "$rc"
}
trap cleanup EXIT
failures=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}
in_root() { chroot "$root" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin LANG=C.UTF-8 "$@"; }

# ------------------------------------------------------------------ the package
step "building the package"
# shellcheck source=tests/packaging/build_deb.sh
source "$(dirname "${BASH_SOURCE[0]}")/build_deb.sh"
build_deb "$build" "$tmp/out"
step "built $(basename "$deb") ($(du -k "$deb" | cut -f1) KiB, $(dpkg-deb -f "$deb" Installed-Size) KiB installed); Depends: $(dpkg-deb -f "$deb" Depends)"

# ------------------------------------------------------------------ a fresh Debian 12
step "debootstrap --variant=minbase bookworm (cache: $cache/debootstrap)"
if ! debootstrap --variant=minbase --cache-dir="$cache/debootstrap" bookworm "$root" "$mirror" \
     >"$tmp/debootstrap.log" 2>&1; then
  tail -n 30 "$tmp/debootstrap.log" >&2
  [[ -f "$root/debootstrap/debootstrap.log" ]] && tail -n 30 "$root/debootstrap/debootstrap.log" >&2
  echo "FAIL: debootstrap" >&2
  exit 1
fi
step "base system ready ($(du -sm --one-file-system "$root" | cut -f1) MB)"
cat >"$root/etc/apt/sources.list" <<EOF
deb $mirror bookworm main
deb $mirror bookworm-updates main
deb $security_mirror bookworm-security main
EOF
cp /etc/resolv.conf "$root/etc/resolv.conf"
# debootstrap leaves its debs in the root's apt cache; they are in $cache/debootstrap already.
rm -f "$root/var/cache/apt/archives/"*.deb
# As on a real machine the package is installed into: proc, sys, dev and devpts.
mount -t proc proc "$root/proc"
mount -t sysfs sysfs "$root/sys"
mount --bind /dev "$root/dev"
mount -t devpts -o newinstance,ptmxmode=0666 devpts "$root/dev/pts"
# invoke-rc.d and deb-systemd-invoke ask policy-rc.d before they start or restart anything:
# this one records every request and forbids it (101), so nothing runs inside the root and an
# attempt by coopnav's maintainer scripts to start the service shows in the record.
printf '#!/bin/sh\necho "$*" >>/var/log/policy-rc.d.log\nexit 101\n' >"$root/usr/sbin/policy-rc.d"
chmod 755 "$root/usr/sbin/policy-rc.d"

# ------------------------------------------------------------------ apt-get install ./coopnav_*.deb
cp "$deb" "$root/tmp/"
# apt's downloads from earlier runs (copied, not bind-mounted: nothing of the build tree is
# mounted into the root, so a failed cleanup can never delete it).
cp "$cache/apt/"*.deb "$root/var/cache/apt/archives/" 2>/dev/null || true
step "apt-get update"
in_root apt-get -q -o Acquire::Retries=3 update >"$tmp/apt-update.log" 2>&1 || {
  cat "$tmp/apt-update.log" >&2
  echo "FAIL: apt-get update in the root" >&2
  exit 1
}
step "apt-get install ./$(basename "$deb")"
if ! in_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -q -o Acquire::Retries=3 \
     "/tmp/$(basename "$deb")" >"$tmp/apt-install.log" 2>&1; then
  tail -n 40 "$tmp/apt-install.log" >&2
  echo "FAIL: apt-get install of the package in a fresh Debian 12" >&2
  exit 1
fi
cp -u "$root/var/cache/apt/archives/"*.deb "$cache/apt/" 2>/dev/null || true
# apt's summary line: "0 upgraded, 97 newly installed, 0 to remove and 0 not upgraded."
newly=$(sed -n 's/.* \([0-9]*\) newly installed.*/\1/p' "$tmp/apt-install.log")
step "installed ${newly:-?} packages (coopnav and its dependencies)"
status=$(in_root dpkg-query -W -f='${Status} ${Version}' coopnav 2>&1) || true
[[ "$status" == "install ok installed $(dpkg-deb -f "$deb" Version)" ]] ||
  fail "dpkg says of coopnav: '$status'"
# The postinst's first-install hint reached the administrator.
grep -q "systemctl enable --now coopnavd" "$tmp/apt-install.log" ||
  fail "the install did not print how to enable the service"

# ------------------------------------------------------------------ what the package did
# The system user and group the unit runs as: a system uid, no login shell, no home.
if entry=$(in_root getent passwd coopnav); then
  IFS=: read -r _ _ uid gid _ home shell <<<"$entry"
  ((uid < 1000)) || fail "coopnav has uid $uid, not a system uid"
  [[ "$shell" == /usr/sbin/nologin || "$shell" == /bin/false ]] || fail "coopnav has login shell $shell"
  [[ ! -e "$root$home" ]] || fail "coopnav's home $home exists"
  group_gid=$(in_root getent group coopnav | cut -d: -f3) || true
  [[ -n "$group_gid" && "$group_gid" == "$gid" ]] || fail "coopnav's primary group is not the group coopnav"
else
  fail "the install did not create the system user coopnav"
fi
# Installed and known to systemd, but not enabled: no enablement symlink anywhere.
[[ -f "$root/lib/systemd/system/coopnavd.service" ]] || fail "the unit is not installed"
if wants=$(find "$root/etc/systemd/system" -name 'coopnavd.service' 2>/dev/null) && [[ -n "$wants" ]]; then
  fail "the service was enabled: $wants"
fi
if in_root test -x /usr/bin/systemctl; then
  enabled=$(in_root systemctl is-enabled coopnavd.service 2>&1) || true
  [[ "$enabled" == disabled ]] || fail "systemctl is-enabled coopnavd says '$enabled', expected 'disabled'"
else
  fail "systemd (Recommends) was not installed with the package"
fi
# ... and not started: no start request for it, and no process of the root runs the daemon.
if grep -s coopnavd "$root/var/log/policy-rc.d.log"; then
  fail "a maintainer script asked to start or restart coopnavd (policy-rc.d log above)"
fi
if grep -E "Running in chroot, ignoring (command|request).*(start|restart)" "$tmp/apt-install.log" | grep -q coopnavd; then
  fail "a maintainer script ran systemctl start on coopnavd"
fi
for p in /proc/[0-9]*; do
  if [[ "$(readlink "$p/root" 2>/dev/null)" == "$root" ]] &&
     [[ "$(readlink "$p/exe" 2>/dev/null)" == "$root/usr/bin/coopnavd" ]]; then
    fail "coopnavd runs inside the root (pid ${p#/proc/})"
  fi
done
# The installed daemon validates the installed configuration, as root and as the service user
# (the unit's ExecStartPre runs as User=coopnav: it must be able to read every file).
for user in root coopnav; do
  if out=$(cd / && chroot --userspec="$user:$user" "$root" /usr/bin/env -i PATH=/usr/bin:/bin \
             /usr/bin/coopnavd --check-config /etc/coopnav/coopnavd.yaml 2>&1); then
    grep -qxF "/etc/coopnav/coopnavd.yaml: configuration is valid (robot pr2)" <<<"$out" ||
      fail "check-config as $user said: $out"
  else
    fail "coopnavd --check-config /etc/coopnav/coopnavd.yaml as $user failed: $out"
  fi
done
# The check is real: a broken edit of the installed file is refused, naming the key.
cp "$root/etc/coopnav/coopnavd.yaml" "$root/tmp/broken.yaml"
sed -i 's/^\(  rate_hz:\).*/\1 -5.0/' "$root/tmp/broken.yaml"
cmp -s "$root/etc/coopnav/coopnavd.yaml" "$root/tmp/broken.yaml" && fail "could not break the copy (no '  rate_hz:' line)"
set +e
out=$(in_root /usr/bin/coopnavd --check-config /tmp/broken.yaml 2>&1)
rc=$?
set -e
[[ $rc != 0 ]] || fail "check-config accepted rate_hz -5"
grep -q "rate_hz" <<<"$out" || fail "check-config of the broken copy did not name rate_hz: $out"
if out=$(in_root /usr/bin/coopnav --help 2>&1); then
  for cmd in info record replay sim eval; do
    grep -Eq "^ +$cmd( |$)" <<<"$out" || fail "coopnav --help does not list '$cmd': $out"
  done
else
  fail "coopnav --help failed: $out"
fi
# Documentation and conffiles where deployment.md says.
[[ -f "$root/usr/share/doc/coopnav/deployment.md" ]] || fail "/usr/share/doc/coopnav/deployment.md missing"
if [[ -d "$src/docs/img" ]]; then
  while read -r f; do
    [[ -f "$root/usr/share/doc/coopnav/${f#"$src"/docs/}" ]] || fail "/usr/share/doc/coopnav/${f#"$src"/docs/} missing"
  done < <(find "$src/docs/img" -type f -name '*.png')
fi
conffiles=$(in_root dpkg-query -W -f='${Conffiles}' coopnav | awk 'NF {print $1}' | sort)
expected=$(cd "$src/config" && find . -type f \( -name '*.yaml' -o -name '*.xml' \) | sed 's#^\./#/etc/coopnav/#' | sort)
[[ "$conffiles" == "$expected" ]] || fail "dpkg's conffiles differ from config/: $conffiles"

# ------------------------------------------------------------------ remove, purge
step "apt-get purge coopnav"
if in_root env DEBIAN_FRONTEND=noninteractive apt-get purge -y -q coopnav >"$tmp/apt-purge.log" 2>&1; then
  [[ ! -e "$root/etc/coopnav" ]] || fail "purge left /etc/coopnav"
  [[ ! -e "$root/usr/bin/coopnavd" ]] || fail "purge left /usr/bin/coopnavd"
  in_root getent passwd coopnav >/dev/null || fail "purge removed the system user (Debian keeps it)"
else
  tail -n 20 "$tmp/apt-purge.log" >&2
  fail "apt-get purge coopnav"
fi

step "chroot install test: $failures failure(s)"
((failures == 0))
