#!/usr/bin/env bash
# The platform as users get it, from the release build (no second build):
#   package.sh install BUILD PREFIX            cmake --install into PREFIX; the files a user needs are there
#   package.sh example BUILD PREFIX SRC WORK   examples/firmware configured with find_package(stereovp)
#                                              against PREFIX, built, and its ctest run on the installed stereovp
#   package.sh deb BUILD PREFIX WORK           cpack -G DEB: stereovp_<version>_<arch>.deb holding exactly the
#                                              installed files, under /usr, with its runtime dependencies
set -euo pipefail
mode=$1 build=$2 prefix=$3
fail() { echo "package.sh $mode: $*" >&2; exit 1; }

# Files every install must have (the rest -- docs -- may grow).
required=(
  bin/stereovp
  include/stereovp/firmware.h include/stereovp/firmware_abi.h include/stereovp/hal.h
  include/stereovp/stereovp_regs.h include/stereovp/stereovp_regmap.h include/stereovp/stereo_app.h include/stereovp/fw_check.h
  include/stereovp/board.h include/stereovp/pu.h include/stereovp/memctrl.h include/stereovp/vga.h
  lib/libstereovp_fw.a
  lib/cmake/stereovp/stereovpConfig.cmake lib/cmake/stereovp/stereovpConfigVersion.cmake
  lib/cmake/stereovp/stereovpTargets.cmake
  share/doc/stereovp/README.md share/doc/stereovp/firmware.md
  share/stereovp/examples/firmware/CMakeLists.txt share/stereovp/examples/firmware/myfw.c
  share/bash-completion/completions/stereovp
)
installed_files() { (cd "$1" && find . -type f -o -type l | sed 's|^\./||' | sort); }

case $mode in
  install)
    rm -rf "$prefix"
    cmake --install "$build" --prefix "$prefix" >/dev/null
    for f in "${required[@]}"; do [ -e "$prefix/$f" ] || fail "missing $f"; done
    "$prefix/bin/stereovp" --version | grep -q '^stereovp ' || fail "installed stereovp --version"
    echo "installed $(installed_files "$prefix" | wc -l) files into $prefix"
    ;;
  example)
    src=$4 work=$5
    rm -rf "$work"
    cmake -S "$src" -B "$work" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
    cmake --build "$work"
    ctest --test-dir "$work" --output-on-failure -V | tee "$work/ctest.log"
    # The test ran the installed platform, not the build tree's.
    grep -q "Test command: $prefix/bin/stereovp \"run\" \"--firmware\" \"$work/libmyfw.so\"" "$work/ctest.log" ||
      fail "the example's test did not run $prefix/bin/stereovp"
    ;;
  deb)
    work=$4
    rm -rf "$work"
    mkdir -p "$work"
    version=$(sed -n 's/^set(CPACK_PACKAGE_VERSION "\(.*\)")$/\1/p' "$build/CPackConfig.cmake")
    cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work" >"$work/cpack.log" || { cat "$work/cpack.log"; fail "cpack"; }
    deb="$work/stereovp_${version}_$(dpkg --print-architecture).deb"
    [ -f "$deb" ] || fail "no $deb (cpack wrote: $(ls "$work"))"
    dpkg-deb -c "$deb" | awk '$1 !~ /^d/ {print $6}' | sed 's|^\./usr/||' | sort >"$work/deb_files"
    installed_files "$prefix" >"$work/install_files"
    diff -u "$work/install_files" "$work/deb_files" || fail "the package's files differ from the install's"
    depends=$(dpkg-deb -f "$deb" Depends)
    for d in libsystemc libopencv-core libopencv-imgcodecs libstdc++6; do
      [[ $depends == *"$d"* ]] || fail "Depends lacks $d: $depends"
    done
    [ "$(dpkg-deb -f "$deb" Package)" = stereovp ] || fail "package name"
    echo "$(basename "$deb"): $(wc -l <"$work/deb_files") files; Depends: $depends"
    ;;
  *) fail "unknown mode" ;;
esac
