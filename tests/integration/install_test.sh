#!/bin/bash
# make install lays out what the README's "Using it" needs (issue 14 part 5): `cmake --install BUILD --prefix
# /usr` into a temporary DESTDIR must give fsdynd and fsdyn in usr/bin (both answer --help), the systemd unit
# naming /usr/bin/fsdynd and /etc/fsdyn/fsdynd.conf, that config file, and a bash completion that defines
# `complete -F _fsdyn fsdyn`. With --package, also builds the Debian package (cpack -G DEB) and checks that
# `dpkg -c` lists the same files.
#   install_test.sh BUILD_DIR [--package]
set -euo pipefail
build=$1
mode=${2:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

expected=(usr/bin/fsdynd usr/bin/fsdyn usr/lib/systemd/system/fsdynd.service etc/fsdyn/fsdynd.conf
          usr/share/bash-completion/completions/fsdyn usr/share/doc/fsdyn/fsdynd.conf.example)

DESTDIR="$tmp/root" cmake --install "$build" --prefix /usr >"$tmp/install.log" 2>&1 || { cat "$tmp/install.log"; fail "cmake --install failed"; }
for f in "${expected[@]}"; do [[ -e "$tmp/root/$f" ]] || fail "make install did not lay out $f"; done
for b in fsdynd fsdyn; do
  [[ -x "$tmp/root/usr/bin/$b" ]] || fail "usr/bin/$b is not executable"
  "$tmp/root/usr/bin/$b" --help >/dev/null || fail "installed $b --help failed"
done
unit="$tmp/root/usr/lib/systemd/system/fsdynd.service"
grep -qx 'ExecStart=/usr/bin/fsdynd --config /etc/fsdyn/fsdynd.conf' "$unit" || fail "unit's ExecStart: $(grep ExecStart "$unit")"
bash -c "source '$tmp/root/usr/share/bash-completion/completions/fsdyn' && complete -p fsdyn" | grep -q _fsdyn ||
  fail "the bash completion does not register _fsdyn"
# The completion offers subcommands, and a subcommand's flags read from the installed CLI's --help.
words=$(PATH="$tmp/root/usr/bin:$PATH" bash -c "source '$tmp/root/usr/share/bash-completion/completions/fsdyn'
  COMP_WORDS=(fsdyn su); COMP_CWORD=1; _fsdyn; echo \${COMPREPLY[*]}
  COMP_WORDS=(fsdyn submit --wa); COMP_CWORD=2; _fsdyn; echo \${COMPREPLY[*]}")
grep -qw submit <<<"$words" || fail "completion of 'fsdyn su' gave: $words"
grep -qw -- --wait <<<"$words" || fail "completion of 'fsdyn submit --wa' gave: $words"
echo "make install: ${#expected[@]} files laid out under DESTDIR with PREFIX=/usr"

if [[ "$mode" == "--package" ]]; then
  command -v cpack >/dev/null && command -v dpkg >/dev/null || { echo "no cpack or dpkg: skipped"; exit 77; }
  (cd "$tmp" && cpack -G DEB --config "$build/CPackConfig.cmake" >"$tmp/cpack.log" 2>&1) || { cat "$tmp/cpack.log"; fail "cpack -G DEB failed"; }
  deb=$(ls "$tmp"/*.deb 2>/dev/null | head -1)
  [[ -n "$deb" ]] || fail "cpack made no .deb"
  listing=$(dpkg -c "$deb")
  for f in "${expected[@]}"; do grep -q " ./$f\$" <<<"$listing" || fail "$(basename "$deb") does not hold $f"; done
  dpkg-deb -f "$deb" Depends | grep -q libgrpc || fail "the package's Depends misses the gRPC library: $(dpkg-deb -f "$deb" Depends)"
  echo "cpack -G DEB: $(basename "$deb") holds all ${#expected[@]} files"
fi
