# bash completion of the fsdyn CLI (docs/cli.md): subcommands, their flags (read from `fsdyn CMD --help`), the
# values of --state, --kind and --format, and example names for
# `fsdyn submit --example` / `fsdyn examples show` (asked of the server, quietly, when one is reachable).
# Installed to share/bash-completion/completions/fsdyn by `make install` and the Debian package.

_fsdyn() {
  local cur prev words cword
  if declare -F _init_completion >/dev/null 2>&1; then
    _init_completion || return
  else
    cur="${COMP_WORDS[COMP_CWORD]}"
    prev="${COMP_WORDS[COMP_CWORD-1]}"
    words=("${COMP_WORDS[@]}")
    cword=$COMP_CWORD
  fi
  local global="--addr --token --ca-file --cert --key --help"
  local commands="submit watch list get cancel delete history examples rig plot compare export artifacts"
  local cmd="" i
  for ((i = 1; i < cword; i++)); do
    case "${words[i]}" in
      --addr|--token|--ca-file|--cert|--key) ((i++)) ;;
      -*) ;;
      *) cmd="${words[i]}"; break ;;
    esac
  done
  case "$prev" in
    --ca-file|--cert|--key|--reference|-d)
      COMPREPLY=($(compgen -f -- "$cur")); return ;;
    -o|--output)  # a file for plot, history and export; table or json elsewhere
      case "$cmd" in
        plot|history|export) COMPREPLY=($(compgen -f -- "$cur")) ;;
        *) COMPREPLY=($(compgen -W "table json" -- "$cur")) ;;
      esac
      return ;;
    --example)
      COMPREPLY=($(compgen -W "$(fsdyn examples list 2>/dev/null | awk 'NR > 1 {print $1}')" -- "$cur")); return ;;
    --state)
      COMPREPLY=($(compgen -W "QUEUED RUNNING CANCELLING SUCCEEDED FAILED CANCELLED" -- "$cur")); return ;;
    --kind)
      COMPREPLY=($(compgen -W "rig sweep flex slosh swim" -- "$cur")); return ;;
    --format)
      COMPREPLY=($(compgen -W "csv json hdf5 vtk png svg pdf" -- "$cur")); return ;;
  esac
  if [[ -z "$cmd" ]]; then
    COMPREPLY=($(compgen -W "$commands $global" -- "$cur"))
    return
  fi
  # Flags from the CLI's own help, so that they never drift from the binary.
  local flags
  flags="$(fsdyn "$cmd" --help 2>/dev/null | grep -oE -- '(^|[ ,])--?[a-z][a-z0-9-]*' | tr -d ' ,' | sort -u)"
  case "$cmd" in
    examples) flags="list show $flags" ;;
    rig) flags="stability $flags" ;;
  esac
  if [[ "$cur" == -* || "$cmd" == "examples" || "$cmd" == "rig" ]]; then
    COMPREPLY=($(compgen -W "$flags" -- "$cur"))
  else
    COMPREPLY=($(compgen -f -- "$cur"))
  fi
}
complete -F _fsdyn fsdyn
