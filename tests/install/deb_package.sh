#!/usr/bin/env bash
# install.deb_package: `cpack -G DEB` from the build, the three packages checked (control fields,
# dependencies, files, conffile, maintainer scripts, systemd units, the environment file),
# unpacked into a scratch root (dpkg-deb -x: nothing is installed on this machine), the
# installed cov-run run there (the same summary.json as the build's, bit for bit) and the
# consumer project built against the unpacked cov-dev.
#   deb_package.sh BUILD_DIR VERSION CONSUMER_SOURCE WORK_DIR CXX [LAUNCHER]
set -euo pipefail
BUILD="$1" VERSION="$2" CONSUMER="$3" WORK="$4" CXX="$5" LAUNCHER="${6:-}"
fail() { echo "FAIL: $*"; exit 1; }
for tool in cpack dpkg-deb dpkg-shlibdeps file objdump systemd-analyze; do
  command -v "$tool" > /dev/null || fail "no $tool (scripts/install-deps.sh installs it)"
done
rm -rf "$WORK" && mkdir -p "$WORK"
start=$(date +%s%N)

# --- build the packages
cpack -G DEB --config "$BUILD/CPackConfig.cmake" -B "$WORK/out" > "$WORK/cpack.log" 2>&1 ||
  { cat "$WORK/cpack.log"; fail "cpack -G DEB"; }
shopt -s nullglob
rt=("$WORK"/out/cov_*.deb) dev=("$WORK"/out/cov-dev_*.deb) view=("$WORK"/out/cov-view_*.deb)
[ ${#rt[@]} -eq 1 ] && [ ${#dev[@]} -eq 1 ] && [ ${#view[@]} -eq 1 ] ||
  fail "expected cov_*.deb, cov-dev_*.deb and cov-view_*.deb"
rt=${rt[0]} dev=${dev[0]} view=${view[0]}
ls -l "$rt" "$dev" "$view" | awk '{ print $5, $NF }'
field() { dpkg-deb -f "$1" "$2"; }
[ "$(field "$rt" Package)" = cov ] || fail "runtime package name: $(field "$rt" Package)"
[ "$(field "$dev" Package)" = cov-dev ] || fail "dev package name: $(field "$dev" Package)"
[ "$(field "$view" Package)" = cov-view ] || fail "viewer package name: $(field "$view" Package)"
for deb in "$rt" "$dev" "$view"; do
  [ "$(field "$deb" Version)" = "$VERSION-1" ] || fail "$deb: version $(field "$deb" Version), not $VERSION-1"
done

# --- the files: the packages hold every file of a plain `cmake --install` between them, each
# in one package (programs, scenarios and .lcm files in cov; libraries, headers and the CMake
# config in cov-dev; the viewer alone in cov-view), and cov adds the services' files
cmake --install "$BUILD" --prefix "$WORK/plain" > /dev/null
(cd "$WORK/plain" && find . -type f | sed 's|^\./|/usr/|' | sort) > "$WORK/plain.txt"
files() { dpkg-deb -c "$1" | awk '$1 !~ /^d/ { sub(/^\./, "", $6); print $6 }' | sort; }
files "$rt" > "$WORK/rt.txt"
files "$dev" > "$WORK/dev.txt"
files "$view" > "$WORK/view.txt"
twice=$(sort "$WORK/rt.txt" "$WORK/dev.txt" "$WORK/view.txt" | uniq -d)
[ -z "$twice" ] || fail "in two packages: $twice"
[ "$(cat "$WORK/view.txt")" = /usr/bin/cov-view ] || fail "cov-view holds $(cat "$WORK/view.txt")"
services="/etc/cov/cov.env
/usr/lib/systemd/system/cov-agent@.service
/usr/lib/systemd/system/cov-coordinator.service
/usr/lib/systemd/system/cov-sim.service
/usr/lib/sysusers.d/cov.conf
/usr/share/doc/cov/README.md
/usr/share/doc/cov/ROBOTS.md"
expected=$(printf '%s\n%s\n' "$(cat "$WORK/plain.txt")" "$services" | sort)
got=$(sort "$WORK/rt.txt" "$WORK/dev.txt" "$WORK/view.txt")
[ "$expected" = "$got" ] || { diff <(echo "$expected") <(echo "$got") || true; fail "the packages' files differ from cmake --install's + the services' (< missing, > extra)"; }
if grep -vE '^/usr/(bin|share/cov|share/doc/cov|lib/systemd/system|lib/sysusers.d)/|^/etc/cov/' "$WORK/rt.txt"; then
  fail "files of cov outside the programs, the data and the services (above)"
fi
if grep -vE '^/usr/(include/cov|lib/[^/]*\.a$|lib/cmake/cov/)' "$WORK/dev.txt"; then
  fail "files of cov-dev outside the headers, the library and the CMake config (above)"
fi
for f in /usr/bin/cov-agent /usr/bin/cov-coordinator /usr/bin/cov-sim /usr/bin/cov-run \
  /usr/bin/cov-base-adapter /usr/share/cov/scenarios/paper-sim1.ini /usr/share/cov/lcmtypes/cov/command_t.lcm; do
  grep -qx "$f" "$WORK/rt.txt" || fail "not in cov: $f"
done
for f in /usr/lib/libcov.a /usr/include/cov/tick_t.hpp /usr/lib/cmake/cov/covConfig.cmake; do
  grep -qx "$f" "$WORK/dev.txt" || fail "not in cov-dev: $f"
done

# --- control: the conffile, the maintainer scripts
dpkg-deb -e "$rt" "$WORK/control"
[ "$(cat "$WORK/control/conffiles")" = /etc/cov/cov.env ] || fail "conffiles: $(cat "$WORK/control/conffiles")"
for s in postinst prerm postrm; do
  [ -x "$WORK/control/$s" ] || fail "no executable $s"
  sh -n "$WORK/control/$s" || fail "$s: not a valid sh script"
done
grep -q 'systemd-sysusers cov.conf' "$WORK/control/postinst" || fail "postinst does not make the user"

# --- unpacked into a scratch root
root="$WORK/root"
dpkg-deb -x "$rt" "$root"
dpkg-deb -x "$dev" "$root"
dpkg-deb -x "$view" "$root"

# the dependencies: each library a program needs (NEEDED) belongs to a package that its
# package's Depends names (dpkg-shlibdeps made the lists); no window library on a robot
depends=$(field "$rt" Depends) view_depends=$(field "$view" Depends)
echo "Depends: $depends"
echo "cov-view Depends: $view_depends"
if grep -oE 'libopencv-highgui[^ ,]*|libgtk[^ ,]*' <<< "$depends"; then
  fail "cov depends on a window library (above)"
fi
[[ ", $view_depends," == *", cov (= $VERSION-1),"* ]] || fail "cov-view does not depend on cov (= $VERSION-1)"
owner() { # the package holding a file (merged /usr: dpkg may know either path)
  local p; p=$(readlink -f "$1")
  { dpkg -S "$p" 2> /dev/null || dpkg -S "${p#/usr}" 2> /dev/null || dpkg -S "/usr$p"; } |
    head -1 | cut -d: -f1
}
declare -A owners
for prog in "$root"/usr/bin/*; do
  ldd "$prog" > "$WORK/ldd.txt"
  for lib in $(objdump -p "$prog" | awk '$1 == "NEEDED" { print $2 }'); do
    path=$(awk -v l="$lib" '$1 == l { print $3 }' "$WORK/ldd.txt")
    [ -n "$path" ] || fail "$prog: $lib not found"
    [ -n "${owners[$path]:-}" ] || owners[$path]=$(owner "$path")
    pkg=${owners[$path]}
    needs=$depends
    [ "$(basename "$prog")" != cov-view ] || needs=$view_depends
    [[ ", $needs," =~ [\ ,]"$pkg"[\ ,] ]] || fail "$(basename "$prog") needs $lib of $pkg, not in its Depends"
  done
done

# the units: what each runs, as whom, from which environment file
units="$root/usr/lib/systemd/system"
# the user, as the postinst makes it (systemd-sysusers cov.conf), in the scratch root
systemd-sysusers --root="$root" cov.conf > /dev/null 2>&1 || fail "systemd-sysusers cov.conf"
grep -q '^cov:x:[0-9]*:[0-9]*:.*:/usr/sbin/nologin$' "$root/etc/passwd" ||
  fail "sysusers.d/cov.conf makes no user cov without a login: $(cat "$root/etc/passwd")"
grep -q '^cov:x:' "$root/etc/group" || fail "sysusers.d/cov.conf makes no group cov"
exec_start() { sed -n 's/^ExecStart=//p' "$units/$1"; }
[[ "$(exec_start cov-agent@.service)" == "/usr/bin/cov-agent \${COV_SCENARIO} --id %i "* ]] ||
  fail "cov-agent@: ExecStart=$(exec_start cov-agent@.service)"
[[ "$(exec_start cov-coordinator.service)" == "/usr/bin/cov-coordinator \${COV_SCENARIO} "* ]] ||
  fail "cov-coordinator: ExecStart=$(exec_start cov-coordinator.service)"
[[ "$(exec_start cov-sim.service)" == "/usr/bin/cov-sim \${COV_SCENARIO} "* ]] ||
  fail "cov-sim: ExecStart=$(exec_start cov-sim.service)"
env_file="$root/etc/cov/cov.env"
for unit in cov-agent@.service cov-coordinator.service cov-sim.service; do
  for line in EnvironmentFile=/etc/cov/cov.env User=cov Restart=on-failure NoNewPrivileges=yes \
    ProtectSystem=strict CapabilityBoundingSet=; do
    grep -qx "$line" "$units/$unit" || fail "$unit: no $line"
  done
  # every variable it uses is set in the environment file
  for var in $(exec_start "$unit" | grep -oE '\$\{?[A-Z_]+' | tr -d '${' | sort -u); do
    grep -qE "^$var=" "$env_file" || fail "$unit uses \$$var, which cov.env does not set"
  done
done
# systemd's own check, against a copy of this machine's units (the targets they name) with
# the package's: any warning (an unknown key, a bad value, a missing program) fails
vroot="$WORK/verify-root"
mkdir -p "$vroot/usr/lib/systemd" && cp -a /lib/systemd/system "$vroot/usr/lib/systemd/"
cp -a "$root/." "$vroot/"
for unit in cov-agent@0.service cov-coordinator.service cov-sim.service; do
  out=$(systemd-analyze verify --root="$vroot" "$unit" 2>&1) || fail "systemd-analyze verify $unit: $out"
  [ -z "$out" ] || fail "systemd-analyze verify $unit: $out"
done
systemd-analyze security --offline=true --root="$vroot" cov-agent@0.service 2>&1 | tail -1

# the environment file's values, as a robot gets them
val() { sed -n "s/^$1=//p" "$env_file"; }
[ -f "$root$(val COV_SCENARIO)" ] || fail "COV_SCENARIO=$(val COV_SCENARIO) is not in the package"
[[ "$(val COV_MODE)" =~ ^(lockstep|realtime)$ ]] || fail "COV_MODE=$(val COV_MODE)"
[[ "$(val LCM_DEFAULT_URL)" == udpm://* ]] || fail "LCM_DEFAULT_URL=$(val LCM_DEFAULT_URL)"
[ -n "$(val COV_MISSION)" ] || fail "COV_MISSION is empty"

# --- the unpacked programs run: each prints its help, and cov-run gives the build's numbers
for prog in "$root"/usr/bin/*; do
  "$prog" --help > /dev/null || fail "$(basename "$prog") --help"
done
run() { "$1" "$2" --seed 3 --set mission.duration=20 --no-plots --quiet --out "$3" > "$3.log"; }
run "$root/usr/bin/cov-run" "$root/usr/share/cov/scenarios/paper-sim1.ini" "$WORK/run-deb"
run "$BUILD/bin/cov-run" "$WORK/plain/share/cov/scenarios/paper-sim1.ini" "$WORK/run-build"
strip_names() { grep -vE '"(scenario|wall_seconds)"' "$1"; }
[ -s "$WORK/run-deb/summary.json" ] || fail "the unpacked cov-run wrote no summary.json"
diff <(strip_names "$WORK/run-deb/summary.json") <(strip_names "$WORK/run-build/summary.json") ||
  fail "the unpacked cov-run's summary.json differs from the build's"
grep -o '"steady_error": [^,]*' "$WORK/run-deb/summary.json"
# every scenario of the package loads from where it is installed (its PNGs beside it)
for scen in "$root"/usr/share/cov/scenarios/*.ini; do
  "$root/usr/bin/cov-run" "$scen" --set mission.duration=1 --no-plots --quiet \
    --out "$WORK/run-$(basename "$scen" .ini)" > /dev/null ||
    fail "the unpacked cov-run on the unpacked $(basename "$scen")"
done

# --- cov-dev: the consumer project configured against the unpacked /usr, built and run; each
# package its configure found (Eigen, MRPT, OpenCV, LCM's .pc and pkg-config) is in Depends
launcher=()
[ -z "$LAUNCHER" ] || launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER="$LAUNCHER")
cmake -S "$CONSUMER" -B "$WORK/consumer" -G Ninja -DCMAKE_CXX_COMPILER="$CXX" \
  -DCMAKE_PREFIX_PATH="$root/usr" "${launcher[@]}" \
  > "$WORK/consumer.log" 2>&1 || { cat "$WORK/consumer.log"; fail "configure the consumer"; }
grep -q "^cov_DIR:PATH=$root/usr/lib/cmake/cov" "$WORK/consumer/CMakeCache.txt" ||
  fail "the consumer did not find the unpacked cov-dev"
depends_dev=$(field "$dev" Depends)
echo "cov-dev Depends: $depends_dev"
# what installing cov-dev brings: its Depends and theirs (pkg-config is pkgconf-bin's
# /usr/bin/pkg-config through pkgconf)
brings=$(apt-cache depends --recurse --installed --no-recommends --no-suggests --no-conflicts \
  --no-breaks --no-replaces --no-enhances $(echo "$depends_dev" | tr ',' '\n' | awk '{ print $1 }') |
  grep -v '^ ' | sort -u)
for var in Eigen3_DIR mrpt-containers_DIR mrpt-config_DIR OpenCV_DIR PKG_CONFIG_EXECUTABLE; do
  path=$(sed -n "s/^$var:[A-Z]*=//p" "$WORK/consumer/CMakeCache.txt")
  [ -n "$path" ] || fail "the consumer's cache has no $var"
  [ -d "$path" ] && path=$(find "$path" -maxdepth 1 -name '*.cmake' | head -1)
  pkg=$(owner "$path")
  grep -qx "$pkg" <<< "$brings" || fail "cov-dev's config needs $pkg ($var), which its Depends do not bring"
done
lcm_pc=$(pkg-config --variable=pcfiledir lcm)/lcm.pc
grep -qx "$(owner "$lcm_pc")" <<< "$brings" || fail "cov-dev's Depends do not bring lcm.pc"
cmake --build "$WORK/consumer" >> "$WORK/consumer.log" 2>&1 ||
  { tail -30 "$WORK/consumer.log"; fail "build the consumer against cov-dev"; }
"$WORK/consumer/cov_consumer" "$root/usr/share/cov/scenarios/paper-sim1.ini" > "$WORK/consumer.out" ||
  { cat "$WORK/consumer.out"; fail "run the consumer"; }
echo "took $((($(date +%s%N) - start) / 1000000)) ms"
echo PASS
