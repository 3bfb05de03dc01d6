#!/bin/bash
# One check of the installed tree (tests/deploy/CMakeLists.txt registers each step with ctest).
# The expected layout is read from README.md's "Deploying to the robot" table, not from the
# install rules, so the README and `cmake --install` cannot drift apart unnoticed.
#
#   check_install.sh STEP BUILD_DIR STAGE_DIR PREFIX README SIMULATOR(ON|OFF) VERSION [EMULATOR...]
#
# STEP: install | layout | version | check-config | unit | keep-config | prefix-staging
#       | systemd-verify | sysusers (these two need systemd's tools)
set -u
step=$1 build=$2 stage=$3 prefix=$4 readme=$5 simulator=$6 version=$7
shift 7
emulator=("$@")  # qemu-user for a cross build, empty on the host
# The DESTDIR: one shared by the read-only steps, one each for the steps that install again.
case $step in
  keep-config | prefix-staging) root="$stage/$step" ;;
  *) root="$stage/root" ;;
esac
fail() { echo "FAIL: $*" >&2; exit 1; }

install_into() {  # DESTDIR install of the whole build into $1
  rm -rf "$1" && mkdir -p "$1" || fail "cannot make $1"
  DESTDIR="$1" cmake --install "$build" >"$1.log" 2>&1 || { cat "$1.log" >&2; fail "cmake --install into DESTDIR=$1"; }
}

# The README's table rows: | `/usr/local/...` | what | (host builds only) -> relative paths.
readme_files() {
  awk '/^## Deploying to the robot/ {on = 1; next} /^## / {on = 0} on' "$readme" |
    grep -E '^\| `/usr/local/[^`]+` \|' |
    while IFS= read -r row; do
      path=$(sed -E 's/^\| `\/usr\/local\/([^`]+)`.*/\1/' <<<"$row")
      if grep -q 'host build only' <<<"$row" && [ "$simulator" != ON ]; then continue; fi
      echo "$path"
    done | sort
}

tree_files() { (cd "$1" && find . \( -type f -o -type l \) | sed 's|^\./||' | sort); }

run_fidseek() { "${emulator[@]}" "$root$prefix/bin/fidseek" "$@"; }

case $step in
  install)
    install_into "$root"
    echo "installed into DESTDIR=$root"
    ;;
  layout)
    expected=$(readme_files)
    [ -n "$expected" ] || fail "no installed files listed in $readme"
    actual=$(tree_files "$root$prefix")
    outside=$(cd "$root" && find . \( -type f -o -type l \) | sed 's|^\.||' | grep -v "^$prefix/" || true)
    [ -z "$outside" ] || fail "installed outside the prefix $prefix: $outside"
    if [ "$expected" != "$actual" ]; then
      diff <(echo "$expected") <(echo "$actual") >&2
      fail "installed tree (>) differs from README.md's table (<)"
    fi
    echo "$(wc -l <<<"$actual") files, as README.md lists them"
    [ -x "$root$prefix/bin/fidseek" ] || fail "bin/fidseek is not executable"
    ;;
  version)
    out=$(run_fidseek --version) || fail "fidseek --version exited $?"
    echo "$out"
    [ "$(head -n1 <<<"$out")" = "fidseek $version" ] || fail "first line is not 'fidseek $version'"
    ;;
  check-config)
    for config in "$root$prefix/etc/fidseek/fidseek.toml" "$root$prefix/share/fidseek/fidseek.example.toml"; do
      out=$(run_fidseek --check-config "$config") || fail "--check-config $config exited $?: $out"
      [ "$out" = "$config: configuration is valid" ] || fail "unexpected output: $out"
      echo "$out"
    done
    ;;
  unit)
    unit="$root$prefix/lib/systemd/system/fidseek.service"
    exec_start=$(grep -E '^ExecStart=' "$unit" | sed 's/^ExecStart=//')
    [ "$(grep -c '^ExecStart=' "$unit")" = 1 ] || fail "want one ExecStart= line"
    read -r -a argv <<<"$exec_start"
    [ "${argv[0]}" = "$prefix/bin/fidseek" ] || fail "ExecStart runs ${argv[0]}, not $prefix/bin/fidseek"
    config=""
    for ((i = 1; i < ${#argv[@]}; ++i)); do
      [ "${argv[i]}" = --config ] && config=${argv[i + 1]}
    done
    [ "$config" = "$prefix/etc/fidseek/fidseek.toml" ] || fail "ExecStart --config is '$config'"
    [ -f "$root$config" ] || fail "the unit's configuration $config is not installed"
    grep -qE '@[A-Z_]+@' "$unit" && fail "an unsubstituted @VARIABLE@ in $unit"
    grep -qx 'User=fidseek' "$unit" || fail "the unit does not run as the fidseek user"
    grep -qx 'StateDirectory=fidseek' "$unit" || fail "no StateDirectory=fidseek (/var/lib/fidseek)"
    grep -q -- '--log-dir /var/lib/fidseek/' <<<"$exec_start" || fail "run logs not under /var/lib/fidseek"
    sysusers="$root$prefix/lib/sysusers.d/fidseek.conf"
    grep -qE '^u fidseek ' "$sysusers" || fail "sysusers.d does not create the fidseek user"
    for group in dialout gpio; do
      grep -qE "^m fidseek $group\$" "$sysusers" || fail "fidseek is not put in $group"
      grep -q "SupplementaryGroups=.*$group" "$unit" || fail "the unit lacks group $group"
    done
    echo "ExecStart=$exec_start"
    ;;
  keep-config)
    # An operator's edited configuration survives a reinstall; the sample in share/ is refreshed.
    install_into "$root"
    config="$root$prefix/etc/fidseek/fidseek.toml"
    sample="$root$prefix/share/fidseek/fidseek.example.toml"
    echo "# edited by the operator" >>"$config"
    echo "# stray edit" >>"$sample"
    DESTDIR="$root" cmake --install "$build" >"$stage/reinstall.log" 2>&1 || fail "reinstall"
    [ "$(tail -n1 "$config")" = "# edited by the operator" ] || fail "the reinstall overwrote $config"
    [ "$(tail -n1 "$sample")" != "# stray edit" ] || fail "the reinstall did not refresh $sample"
    grep -q "Keeping: $config" "$stage/reinstall.log" || fail "the reinstall did not say it kept $config"
    echo "kept the edited $config, refreshed the sample"
    ;;
  prefix-staging)
    # README's other staging form, `cmake --install BUILD --prefix DIR`, gives the same tree.
    install_into "$root"
    rm -rf "$stage/prefix" && cmake --install "$build" --prefix "$stage/prefix" >"$stage/prefix.log" 2>&1 ||
      fail "cmake --install --prefix $stage/prefix"
    [ "$(tree_files "$root$prefix")" = "$(tree_files "$stage/prefix")" ] || fail "--prefix tree differs from the DESTDIR tree"
    cmp "$root$prefix/lib/systemd/system/fidseek.service" "$stage/prefix/lib/systemd/system/fidseek.service" ||
      fail "the unit depends on the staging form"
    echo "same $(tree_files "$stage/prefix" | wc -l) files"
    ;;
  systemd-verify)
    # systemd-analyze verify checks that ExecStart is executable on this host: a copy of the unit
    # names the staged binary. It reports unknown keys and bad values on stderr, with exit 0.
    dir="$stage/verify" && rm -rf "$dir" && mkdir -p "$dir"
    sed "s|^ExecStart=$prefix/bin/fidseek|ExecStart=$root$prefix/bin/fidseek|" \
      "$root$prefix/lib/systemd/system/fidseek.service" >"$dir/fidseek.service"
    out=$(cd "$dir" && systemd-analyze verify --man=no ./fidseek.service 2>&1) || fail "systemd-analyze verify: $out"
    [ -z "$out" ] || fail "systemd-analyze verify complains: $out"
    echo "systemd-analyze verify: no complaints"
    ;;
  sysusers)
    # The installed sysusers.d entry applied to a scratch root that has only root and dialout.
    dir="$stage/sysusers" && rm -rf "$dir" && mkdir -p "$dir/etc"
    printf 'root:x:0:0:root:/root:/bin/sh\n' >"$dir/etc/passwd"
    printf 'root:x:0:\ndialout:x:20:\n' >"$dir/etc/group"
    systemd-sysusers --root="$dir" "$root$prefix/lib/sysusers.d/fidseek.conf" || fail "systemd-sysusers"
    grep -qE '^fidseek:x:[0-9]+:[0-9]+:[^:]*:/var/lib/fidseek:' "$dir/etc/passwd" || fail "no fidseek user: $(cat "$dir/etc/passwd")"
    grep -qx 'dialout:x:20:fidseek' "$dir/etc/group" || fail "fidseek not in dialout: $(cat "$dir/etc/group")"
    grep -qE '^gpio:x:[0-9]+:fidseek$' "$dir/etc/group" || fail "no gpio group with fidseek: $(cat "$dir/etc/group")"
    echo "fidseek user created, in dialout and gpio"
    ;;
  *) fail "unknown step $step" ;;
esac
