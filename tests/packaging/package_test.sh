#!/usr/bin/env bash
# Builds the Debian package with cpack, checks its metadata and layout, extracts it into a
# throwaway root and runs the extracted daemon from there: the shipped configuration must
# validate and the daemon must come up (DDS profiles found) with every path resolved inside
# that root. Usage: package_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$1
build=$2
domain=${COOPNAV_TEST_DOMAIN_ID:-150}
export SKIP_DEFAULT_XML_FILE=1

tmp=$(mktemp -d)
daemon_pid=
cleanup() {
  if [[ -n "$daemon_pid" ]]; then kill "$daemon_pid" 2>/dev/null || true; fi
  rm -rf "$tmp"
}
trap cleanup EXIT
failures=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}

# ------------------------------------------------------------------ build the package
start=$SECONDS
# shellcheck source=tests/packaging/build_deb.sh
source "$(dirname "${BASH_SOURCE[0]}")/build_deb.sh"
build_deb "$build" "$tmp/out"
echo "built $(basename "$deb") ($(du -k "$deb" | cut -f1) KiB) in $((SECONDS - start)) s"

# ------------------------------------------------------------------ metadata
field() { dpkg-deb -f "$deb" "$1"; }
[[ "$(field Package)" == coopnav ]] || fail "Package is '$(field Package)'"
version=$(sed -n 's/^project(coopnav VERSION \([0-9.]*\).*/\1/p' "$src/CMakeLists.txt")
[[ "$(field Version)" == "$version" ]] || fail "Version '$(field Version)' != project version '$version'"
[[ "$(field Architecture)" == "$(dpkg --print-architecture)" ]] || fail "Architecture '$(field Architecture)'"
depends=$(field Depends)
echo "Depends: $depends"
# The package names in Depends, one a line (alternatives and version constraints dropped).
depends_names=$(tr ',|' '\n\n' <<<"$depends" | awk 'NF {print $1}' | sort -u)
in_depends() { grep -qxF -- "$1" <<<"$depends_names"; }
# Libraries the daemon links: dpkg-shlibdeps must have turned each into its Debian package.
for pkg in libc6 libstdc++6 libfastrtps2.9 libfastcdr1 libyaml-cpp0.7 libsystemd0 libompl16 \
           liboctomap1.9 libcholmod3 adduser; do
  in_depends "$pkg" || fail "Depends lacks $pkg"
done
# Nothing a robot does not need at run time: no -dev package, no build tools.
if grep -Eq -- '-dev$|^cmake|^fastddsgen|^googletest|^libgtest|^libgmock|^libbenchmark' <<<"$depends_names"; then
  fail "Depends names build-time packages: $depends"
fi

dpkg-deb -e "$deb" "$tmp/control"
for script in postinst prerm postrm; do
  [[ -x "$tmp/control/$script" ]] || fail "maintainer script $script missing or not executable"
  sh -n "$tmp/control/$script" || fail "$script: shell syntax error"
done
expected_conffiles=$(cd "$src/config" && find . -type f \( -name '*.yaml' -o -name '*.xml' \) |
  sed 's#^\./#/etc/coopnav/#' | sort)
actual_conffiles=$(sort "$tmp/control/conffiles")
[[ "$actual_conffiles" == "$expected_conffiles" ]] ||
  fail "conffiles differ from config/:"$'\n'"$(diff <(echo "$expected_conffiles") <(echo "$actual_conffiles"))"

# ------------------------------------------------------------------ layout
dpkg-deb -c "$deb" | awk '{print $1, $6}' | sed 's# \./# /#' >"$tmp/contents"
has() { grep -Eq "^$1 $2\$" "$tmp/contents" || fail "package lacks $2 ($1)"; }
has '-rwxr-xr-x' /usr/bin/coopnavd
has '-rwxr-xr-x' /usr/bin/coopnav
has '-rw-r--r--' /etc/coopnav/coopnavd.yaml
has '-rw-r--r--' /etc/coopnav/dds/coopnav_profiles.xml
for f in "$src"/config/robots/*.yaml; do has '-rw-r--r--' "/etc/coopnav/robots/$(basename "$f")"; done
has '-rw-r--r--' /lib/systemd/system/coopnavd.service
has '-rw-r--r--' /usr/share/doc/coopnav/copyright
has '-rw-r--r--' /usr/share/doc/coopnav/README.md
has '-rw-r--r--' /usr/share/doc/coopnav/deployment.md
# Every document and every picture a document shows.
for f in "$src"/docs/*.md "$src"/docs/*.svg "$src"/docs/*.png; do
  [[ -e "$f" ]] && has '-rw-r--r--' "/usr/share/doc/coopnav/$(basename "$f")"
done
# ... and the pictures under docs/img/, at the same relative path (tuning.md links them so).
if [[ -d "$src/docs/img" ]]; then
  while read -r f; do
    has '-rw-r--r--' "/usr/share/doc/coopnav/${f#"$src"/docs/}"
  done < <(find "$src/docs/img" -type f \( -name '*.png' -o -name '*.svg' \))
fi
# Only the layout above: no /usr/local, no headers, static libraries, tests or benchmarks.
if stray=$(awk '{print $2}' "$tmp/contents" | grep -Ev '^/(usr/bin|usr/share/doc/coopnav|etc/coopnav|lib/systemd/system)(/|$)' |
           grep -Ev '^/(usr|usr/share|usr/share/doc|etc|lib|lib/systemd)/?$'); then
  fail "unexpected files in the package:"$'\n'"$stray"
fi
if grep -Eq '/usr/bin/(bench_|.*_test)' "$tmp/contents"; then fail "test or benchmark binaries packaged"; fi

echo "metadata and layout checked at $((SECONDS - start)) s"
# ------------------------------------------------------------------ extract and resolve
root=$tmp/root
dpkg -x "$deb" "$root"
# Every Depends entry (each "a | b" group: one of them) is installed here, so ldd below checks
# the libraries a robot with these packages gets.
# A name may be a virtual package (libspdlog1.10-fmt9 is provided by libspdlog1.10).
dpkg-query -W -f='${db:Status-Abbrev}|${Package}|${Version}|${Provides}\n' >"$tmp/installed"
IFS=',' read -ra groups <<<"$depends"
for group in "${groups[@]}"; do
  ok=0
  IFS='|' read -ra alternatives <<<"$group"
  for alt in "${alternatives[@]}"; do
    name=$(awk '{print $1}' <<<"$alt")
    constraint=$(sed -n 's/.*(\(.*\)).*/\1/p' <<<"$alt")
    installed=$(awk -F'|' -v n="$name" '$1 ~ /^ii/ && $2 == n {print $3}' "$tmp/installed")
    if [[ -z "$installed" && -z "$constraint" ]] &&
       awk -F'|' -v n="$name" '$1 ~ /^ii/ {k = split($4, p, ", "); for (i = 1; i <= k; i++) {
           split(p[i], w, " "); if (w[1] == n) found = 1 }} END {exit !found}' "$tmp/installed"; then
      ok=1
      continue
    fi
    [[ -n "$installed" ]] || continue
    if [[ -n "$constraint" ]]; then
      op=$(awk '{print $1}' <<<"$constraint")
      want=$(awk '{print $2}' <<<"$constraint")
      case $op in '>=') op=ge ;; '<=') op=le ;; '>>') op=gt ;; '<<') op=lt ;; '=') op=eq ;; esac
      dpkg --compare-versions "$installed" "$op" "$want" || continue
    fi
    ok=1
  done
  ((ok)) || fail "dependency '$group' is not installed on this system"
done
for exe in coopnavd coopnav; do
  if ldd "$root/usr/bin/$exe" | grep -q 'not found'; then
    fail "$exe: unresolved libraries:"$'\n'"$(ldd "$root/usr/bin/$exe" | grep 'not found')"
  fi
done
# Every library the daemon links directly (ELF NEEDED) comes from a package named in Depends.
ldd "$root/usr/bin/coopnavd" >"$tmp/ldd"
readelf -d "$root/usr/bin/coopnavd" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p' >"$tmp/needed"
# Debian 12 registers libraries under /lib or /usr/lib, ldd may print either: ask dpkg about
# both spellings and the resolved file, all in one (slow) query.
declare -A lib_of=()
candidates=()
while read -r soname; do
  lib=$(awk -v n="$soname" '$1 == n && $3 ~ /^\// {print $3}' "$tmp/ldd")
  [[ -n "$lib" ]] || { fail "$soname not resolved by ldd"; continue; }
  lib_of[$soname]=$lib
  candidates+=("$lib" "${lib/#\/lib\//\/usr\/lib\/}" "${lib/#\/usr\/lib\//\/lib\/}" "$(readlink -f "$lib")")
done <"$tmp/needed"
dpkg -S "${candidates[@]}" 2>/dev/null >"$tmp/owners" || true
for soname in "${!lib_of[@]}"; do
  lib=${lib_of[$soname]}
  owner=
  for candidate in "$lib" "${lib/#\/lib\//\/usr\/lib\/}" "${lib/#\/usr\/lib\//\/lib\/}" "$(readlink -f "$lib")"; do
    owner=$(awk -v f="$candidate" '{path = $0; sub(/^.*: /, "", path); if (path == f) {sub(/:.*/, "", $1); print $1; exit}}' "$tmp/owners")
    [[ -n "$owner" ]] && break
  done
  [[ -n "$owner" ]] || { fail "$lib belongs to no package"; continue; }
  provided=$(awk -F'|' -v n="$owner" '$2 == n {print $4}' "$tmp/installed" | tr ',' '\n' | awk 'NF {print $1}')
  ok=0
  for name in "$owner" $provided; do in_depends "$name" && ok=1; done
  ((ok)) || fail "$lib ($owner) is not in Depends"
done
((${#lib_of[@]} >= 10)) || fail "only ${#lib_of[@]} NEEDED libraries found: $(cat "$tmp/needed")"

# The unit the package installs starts what the package installs.
unit=$root/lib/systemd/system/coopnavd.service
grep -q '^ExecStart=/usr/bin/coopnavd --config /etc/coopnav/coopnavd.yaml$' "$unit" ||
  fail "unit ExecStart does not run /usr/bin/coopnavd with /etc/coopnav/coopnavd.yaml"
grep -q '^ExecStartPre=/usr/bin/coopnavd --check-config /etc/coopnav/coopnavd.yaml$' "$unit" ||
  fail "unit ExecStartPre does not check /etc/coopnav/coopnavd.yaml"
grep -q '^User=coopnav$' "$unit" || fail "unit does not run as the coopnav user postinst creates"
if command -v systemd-analyze >/dev/null; then
  sed "s#/usr/bin/#$root/usr/bin/#g; s#/etc/coopnav/#$root/etc/coopnav/#g" "$unit" >"$tmp/coopnavd.service"
  systemd-analyze verify "$tmp/coopnavd.service" || fail "systemd-analyze verify of the installed unit"
fi

# The extracted daemon validates the extracted configuration, from an unrelated directory:
# robot profiles resolve against the configuration file's directory, not the working one.
conf=$root/etc/coopnav/coopnavd.yaml
if out=$(cd / && "$root/usr/bin/coopnavd" --check-config "$conf" 2>&1); then
  grep -q "configuration is valid (robot pr2)" <<<"$out" || fail "check-config said: $out"
else
  fail "coopnavd --check-config $conf failed: $out"
fi
# ... and really from that directory: without the root's profile it must fail, naming it.
cp -a "$root/etc/coopnav" "$tmp/etc-broken"
rm "$tmp/etc-broken/robots/pr2.yaml"
set +e
out=$(cd / && "$root/usr/bin/coopnavd" --check-config "$tmp/etc-broken/coopnavd.yaml" 2>&1)
rc=$?
set -e
[[ $rc == 2 ]] || fail "check-config without robots/pr2.yaml exited $rc, expected 2"
grep -q "$tmp/etc-broken/robots/pr2.yaml does not exist" <<<"$out" ||
  fail "check-config without the profile did not name it: $out"

echo "dependencies and configuration checked at $((SECONDS - start)) s"
# The extracted daemon starts (the DDS profiles file resolves under the root), reports ready
# and stops cleanly on SIGTERM, as systemd would run it.
run_daemon() {  # config-file log-file -> sets daemon_pid
  (cd / && exec "$root/usr/bin/coopnavd" --config "$1" --domain "$domain") >"$2" 2>&1 &
  daemon_pid=$!
}
run_daemon "$conf" "$tmp/daemon.log"
for _ in $(seq 100); do
  grep -q '^info: ready' "$tmp/daemon.log" && break
  kill -0 "$daemon_pid" 2>/dev/null || break
  sleep 0.1
done
if grep -q '^info: ready' "$tmp/daemon.log"; then
  kill -TERM "$daemon_pid"
  set +e; wait "$daemon_pid"; rc=$?; set -e
  [[ $rc == 0 ]] || fail "daemon exited $rc after SIGTERM"
else
  fail "extracted daemon did not report ready:"$'\n'"$(cat "$tmp/daemon.log")"
  kill "$daemon_pid" 2>/dev/null || true
  wait "$daemon_pid" 2>/dev/null || true
fi
daemon_pid=
# Without the DDS profiles file next to the configuration, creating the participant fails.
cp -a "$root/etc/coopnav" "$tmp/etc-nodds"
rm "$tmp/etc-nodds/dds/coopnav_profiles.xml"
set +e
(cd / && timeout 20 "$root/usr/bin/coopnavd" --config "$tmp/etc-nodds/coopnavd.yaml" --domain "$domain") >"$tmp/nodds.log" 2>&1
rc=$?
set -e
[[ $rc == 3 ]] || fail "daemon without its DDS profiles file exited $rc, expected 3: $(cat "$tmp/nodds.log")"

echo "extracted daemon run at $((SECONDS - start)) s"
# ------------------------------------------------------------------ maintainer scripts
# postinst with command doubles on PATH: it creates the system user when it is missing, does not
# when it exists, and never enables or starts the service.
mkdir -p "$tmp/fakebin"
for cmd in adduser systemctl deb-systemd-helper deb-systemd-invoke; do
  printf '#!/bin/sh\necho "%s $*" >>"%s"\n' "$cmd" "$tmp/calls" >"$tmp/fakebin/$cmd"
  chmod +x "$tmp/fakebin/$cmd"
done
printf '#!/bin/sh\n[ -n "$FAKE_USER_EXISTS" ] && echo "coopnav:x:999:999::/nonexistent:/usr/sbin/nologin"\n[ -n "$FAKE_USER_EXISTS" ]\n' \
  >"$tmp/fakebin/getent"
chmod +x "$tmp/fakebin/getent"
: >"$tmp/calls"
PATH="$tmp/fakebin:$PATH" sh "$tmp/control/postinst" configure "" >"$tmp/postinst.out" ||
  fail "postinst configure (fresh install) failed"
grep -q '^adduser --system .*coopnav$' "$tmp/calls" || fail "postinst did not create the system user: $(cat "$tmp/calls")"
grep -q 'systemctl enable --now coopnavd' "$tmp/postinst.out" || fail "postinst does not tell how to enable the service"
: >"$tmp/calls"
FAKE_USER_EXISTS=1 PATH="$tmp/fakebin:$PATH" sh "$tmp/control/postinst" configure 0.0.9 >/dev/null ||
  fail "postinst configure (upgrade) failed"
grep -q '^adduser' "$tmp/calls" && fail "postinst re-created an existing user"
for mode in "configure " "configure 0.0.9"; do
  : >"$tmp/calls"
  # shellcheck disable=SC2086
  PATH="$tmp/fakebin:$PATH" sh "$tmp/control/postinst" $mode >/dev/null || true
  # try-restart (upgrade) only restarts a service the administrator already runs.
  if grep -Eq '(^| )(enable|start|unmask|reenable)( |$)' "$tmp/calls"; then
    fail "postinst $mode enables or starts the service: $(cat "$tmp/calls")"
  fi
done
PATH="$tmp/fakebin:$PATH" sh "$tmp/control/postinst" bogus >/dev/null 2>&1 &&
  fail "postinst accepted an unknown action"

# postrm purge inside a scratch root (DPKG_ROOT, as dpkg --root sets it): it removes what is
# left of /etc/coopnav and the enablement an administrator made, and nothing else.
fake=$tmp/purge-root
mkdir -p "$fake/etc/coopnav/robots" "$fake/etc/systemd/system/multi-user.target.wants" \
         "$fake/etc/systemd/system/coopnavd.service.d" "$fake/etc/systemd/system/other.service.d"
touch "$fake/etc/coopnav/robots/my_robot.yaml" "$fake/etc/coopnav/coopnavd.yaml.dpkg-old" \
      "$fake/etc/systemd/system/coopnavd.service.d/override.conf" \
      "$fake/etc/systemd/system/other.service.d/override.conf"
ln -s /lib/systemd/system/coopnavd.service "$fake/etc/systemd/system/multi-user.target.wants/coopnavd.service"
ln -s /lib/systemd/system/ssh.service "$fake/etc/systemd/system/multi-user.target.wants/ssh.service"
: >"$tmp/calls"
DPKG_ROOT=$fake PATH="$tmp/fakebin:$PATH" sh "$tmp/control/postrm" purge || fail "postrm purge failed"
[[ ! -e "$fake/etc/coopnav" ]] || fail "postrm purge left $fake/etc/coopnav"
[[ ! -L "$fake/etc/systemd/system/multi-user.target.wants/coopnavd.service" ]] || fail "postrm purge left the enablement symlink"
[[ ! -e "$fake/etc/systemd/system/coopnavd.service.d" ]] || fail "postrm purge left the drop-in directory"
[[ -L "$fake/etc/systemd/system/multi-user.target.wants/ssh.service" &&
   -e "$fake/etc/systemd/system/other.service.d/override.conf" ]] || fail "postrm purge removed other services' files"
mkdir -p "$fake/etc/coopnav"
DPKG_ROOT=$fake PATH="$tmp/fakebin:$PATH" sh "$tmp/control/postrm" remove || fail "postrm remove failed"
[[ -d "$fake/etc/coopnav" ]] || fail "postrm remove deleted the configuration"
grep -Eq '(^| )(enable|start)( |$)' "$tmp/calls" && fail "postrm enabled or started something: $(cat "$tmp/calls")"

echo "package test: $failures failure(s), $((SECONDS - start)) s"
((failures == 0))
