# Sourced by the packaging tests: build_deb BUILD_DIR OUT_DIR builds the Debian package with
# cpack into OUT_DIR and sets `deb` to the one .deb it made; it exits the test on failure.
build_deb() {
  local build=$1 out=$2
  cpack -G DEB --config "$build/CPackConfig.cmake" -B "$out" >"$out.cpack.log" 2>&1 || {
    cat "$out.cpack.log" >&2
    echo "FAIL: cpack" >&2
    exit 1
  }
  local debs=("$out"/coopnav_*.deb)
  [[ -f "${debs[0]}" && ${#debs[@]} == 1 ]] || { ls -R "$out" >&2; echo "FAIL: no single .deb" >&2; exit 1; }
  deb=${debs[0]}
}
