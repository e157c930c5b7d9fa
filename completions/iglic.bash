# bash completion for iglic: its subcommands, each one's options, the values of its
# enumerated options (the formats), and file names by what each option or operand reads or
# writes. Installed as share/bash-completion/completions/iglic, where bash-completion finds
# it the first time iglic is completed; or enable it by hand with `source iglic.bash`.
#
# It splits the line with bash-completion's _init_completion when that is loaded, and from
# bash's own COMP_WORDS otherwise, so it works without the package too; either way the
# words are read as the shell reads them (quotes, backslashes, ~) and the names it offers
# are inserted by readline, quoted.
#
# The lists below are iglic's --help written out; tests/shell_integration/completion_test.sh
# checks them against the help of the binary, so a new option that is not added here fails
# the test suite.

# shellcheck shell=bash
# shellcheck disable=SC2046 # the lists of extensions are split into words on purpose

# The subcommands, in the order iglic --help lists them.
_iglic_subcommands="classify plot analyze robust plan chart draw"

# Prints SUBCOMMAND's options, as its --help lists them.
_iglic_options() {
  local images="-o --output -f --format --width --height --scale"
  case $1 in
    classify)
      echo "-h --help --psi1 --psi2 --ratio --tg-ratio -i --input --input-format -f --format" \
           "-o --output --keep-going --threads --no-header -q --quiet" ;;
    plot)
      echo "-h --help --input-format $images --title --ratios --degrees --shade --objects" \
           "--keep-going -q --quiet" ;;
    analyze)
      echo "-h --help --input-format -f --format -o --output --vertex-margin --keep-going" \
           "--threads --no-header -q --quiet" ;;
    robust)
      echo "-h --help --sigma-pos --sigma-angle --sigma-cg --samples --seed --input-format" \
           "-f --format -o --output --keep-going --threads -q --quiet" ;;
    plan)
      echo "-h --help --want --fingers --resolution --top --rank --input-format -f --format" \
           "-o --output --map --vertex-margin --keep-going --threads -q --quiet" ;;
    chart) echo "-h --help --ratio $images --title --ratios --degrees --shade" ;;
    draw)
      echo "-h --help --input-format --object --title --no-chart --vertex-margin $images" ;;
  esac
}

# Succeeds if SUBCOMMAND's OPTION is a flag, which takes no value.
_iglic_is_flag() {
  case $2 in
    -h | --help | --keep-going | --degrees | --shade | --objects | --no-chart | --no-header | \
      -q | --quiet) return 0 ;;
  esac
  return 1
}

# Prints the values SUBCOMMAND's enumerated OPTION takes, as its --help lists them; nothing
# for an option whose value is free (a number, an angle, a title).
_iglic_option_values() {
  case $1:$2 in
    classify:--input-format | plot:--input-format) echo "csv jsonl json" ;;
    analyze:--input-format | robust:--input-format | plan:--input-format | draw:--input-format)
      echo "json jsonl" ;;
    classify:-f | classify:--format | analyze:-f | analyze:--format | robust:-f | robust:--format | \
      plan:-f | plan:--format) echo "text csv jsonl json" ;;
    plan:--want) echo "break3 break4 lift lift-clear" ;;
    plan:--rank) echo "margin force" ;;
    plot:-f | plot:--format | chart:-f | chart:--format | draw:-f | draw:--format)
      echo "png svg pdf" ;;
  esac
}

# Prints the file extensions SUBCOMMAND reads as its input, where --input-format does not
# name the format (with it, any file will do).
_iglic_input_extensions() {
  case $1 in
    classify | plot) echo "csv json jsonl ndjson" ;;
    analyze | robust | plan | draw) echo "json jsonl ndjson" ;;
  esac
}

# Prints the extensions of the files SUBCOMMAND's -o writes in output FORMAT (empty when
# not given): a text report may have any name.
_iglic_output_extensions() {
  case $2 in
    "") case $1 in
          classify | analyze | robust) echo "csv json jsonl ndjson txt" ;;
          classify | analyze | plan) echo "csv json jsonl ndjson txt" ;;
          *) echo "png svg pdf" ;;
        esac ;;
    jsonl) echo "jsonl ndjson" ;;
    text) ;;
    *) echo "$2" ;;
  esac
}

# Sets COMPREPLY to the words of LIST that start with $cur.
_iglic_words() {
  local IFS=$' \t\n'
  # shellcheck disable=SC2207 # the words are iglic's own names, without spaces or globs
  COMPREPLY=($(compgen -W "$1" -- "$cur"))
}

# Sets _iglic_unquoted to the shell word RAW as the shell reads it: backslashes and '...'
# and "..." quotes removed, a quote the cursor is still in taken as closed. Sets
# _iglic_kept to the length of the part of it that readline keeps when it inserts a
# completion: up to the last unquoted ":" or "=" that COMP_WORDBREAKS splits words at
# (readline replaces only what follows), 0 when there is none.
_iglic_unquote() {
  local raw=$1 quote="" char i
  _iglic_unquoted="" _iglic_kept=0
  for ((i = 0; i < ${#raw}; i++)); do
    char=${raw:i:1}
    if [ "$quote" = "'" ]; then
      if [ "$char" = "'" ]; then quote=""; else _iglic_unquoted+=$char; fi
    elif [ "$quote" = '"' ]; then
      if [ "$char" = '"' ]; then
        quote=""
      elif [ "$char" = "\\" ] && [[ ${raw:i+1:1} == [\$\`\"\\] ]]; then
        i=$((i + 1))
        _iglic_unquoted+=${raw:i:1}
      else
        _iglic_unquoted+=$char
      fi
    else
      case $char in
        "'" | '"') quote=$char ;;
        "\\") i=$((i + 1)); _iglic_unquoted+=${raw:i:1} ;;
        : | =)
          _iglic_unquoted+=$char
          [[ $COMP_WORDBREAKS == *"$char"* ]] && _iglic_kept=${#_iglic_unquoted} ;;
        *) _iglic_unquoted+=$char ;;
      esac
    fi
  done
}

# Sets words, cword and cur (up to the cursor) from bash's own words, COMP_WORDS, which
# the shell split honouring quotes, joined again where COMP_WORDBREAKS cut a word at ":"
# or "=" ("--format=cs", "t:1.csv"), as bash-completion's _init_completion -n : gives them.
# For plain bash, without bash-completion.
_iglic_words_by_ref() {
  local line=$COMP_LINE i word separate
  words=() cword=0
  for ((i = 0; i < ${#COMP_WORDS[@]}; i++)); do
    word=${COMP_WORDS[i]}
    # A blank before the word in the line starts a new word; so does the command's name.
    [[ $line == [[:blank:]]* || ${#words[@]} -lt 2 ]] && separate=true || separate=false
    line=${line#"${line%%[![:blank:]]*}"}
    line=${line#"$word"}
    if ! $separate && [[ $word =~ ^[:=]+$ || ${COMP_WORDS[i - 1]} =~ ^[:=]+$ ]]; then
      words[${#words[@]} - 1]+=$word
    else
      words+=("$word")
    fi
    ((i == COMP_CWORD)) && cword=$((${#words[@]} - 1))
  done
  ((${#words[@]} > cword)) || words+=("")
  # The current word ends at the cursor.
  cur=${words[cword]}
  local before=${COMP_LINE:0:COMP_POINT}
  while [ -n "$cur" ] && [[ $before != *"$cur" ]]; do cur=${cur%?}; done
  words[cword]=$cur
}

# Prints FILE with a leading ~ or ~USER expanded, to test what it names.
_iglic_expand_tilde() {
  local file=$1 user home
  user=${file%%/*}
  if [[ $user =~ ^~[[:alnum:]._-]*$ ]]; then
    # Only a tilde and a user name's characters are evaluated: nothing else can run.
    eval "home=$user"
    file=$home${file:${#user}}
  fi
  printf '%s' "$file"
}

# Sets COMPREPLY to the directories and the files that end in one of EXTENSIONS (any file
# without extensions) and start with $cur, for readline to insert quoted (-o filenames);
# where none does, readline offers its own file names (-o default), as for `ls`. Says so in
# _iglic_offers_files, for the zsh completion (completions/_iglic), which runs this one and
# must know names from words.
_iglic_files() {
  _iglic_offers_files=true
  compopt -o filenames -o default -o bashdefault 2> /dev/null
  # compgen's names, filtered here rather than by an extglob pattern, which would need the
  # user's shell to have extglob on; upper-case extensions too, as bash-completion's are.
  local file extension
  local -a files
  COMPREPLY=()
  mapfile -t files < <(compgen -f -- "$cur")
  for file in "${files[@]}"; do
    if [ $# -eq 0 ] || [ -d "$(_iglic_expand_tilde "$file")" ]; then
      COMPREPLY+=("$file")
      continue
    fi
    for extension; do
      if [[ ${file,,} == *."$extension" ]]; then
        COMPREPLY+=("$file")
        break
      fi
    done
  done
}

_iglic() {
  local cur prev words cword split=false
  local IFS=$' \t\n'  # the lists below split at blanks, whatever the user's IFS
  _iglic_offers_files=false
  # Readline's own file names only where iglic takes a file (_iglic_files).
  compopt +o default +o bashdefault 2> /dev/null
  if declare -F _init_completion > /dev/null; then
    # -s: "--format=cs" completes as "--format cs" would; -n :, "t:1.csv" is one word.
    _init_completion -s -n : || return
  else
    COMPREPLY=()
    _iglic_words_by_ref
    prev=${words[cword - 1]:-}
    if [[ $cur == --?*=* ]]; then
      prev=${cur%%=*}
      cur=${cur#*=}
      split=true
    fi
  fi
  # The words as the shell reads them; readline replaces only the part of the current
  # word after a ":" or "=" it split at, which the answer must then leave out.
  local i kept
  for ((i = 0; i < cword; i++)); do
    _iglic_unquote "${words[i]}"
    words[i]=$_iglic_unquoted
  done
  _iglic_unquote "$prev"
  prev=$_iglic_unquoted
  _iglic_unquote "$cur"
  cur=$_iglic_unquoted
  kept=$_iglic_kept
  _iglic_complete
  if ((kept > 0)); then
    for i in "${!COMPREPLY[@]}"; do COMPREPLY[i]=${COMPREPLY[i]:kept}; done
  fi
}

# Sets COMPREPLY for words, cword, cur and prev, unquoted, and split ("--opt=" before cur).
_iglic_complete() {
  # What the words before the cursor say: the subcommand, how many operands it has, the
  # formats chosen, and whether "--" ended its options.
  local subcommand="" operands=0 after_separator=false format="" input_format=""
  local i word
  for ((i = 1; i < cword; i++)); do
    word=${words[i]}
    if [ -z "$subcommand" ]; then
      [[ $word == -* ]] || subcommand=$word
      continue
    fi
    if $after_separator; then
      operands=$((operands + 1))
      continue
    fi
    case $word in
      --) after_separator=true ;;
      -f=* | --format=*) format=${word#*=} ;;
      --input-format=*) input_format=${word#*=} ;;
      -*=*) ;;
      -f | --format) format=${words[i + 1]:-}; i=$((i + 1)) ;;
      --input-format) input_format=${words[i + 1]:-}; i=$((i + 1)) ;;
      -*) _iglic_is_flag "$subcommand" "$word" || i=$((i + 1)) ;;
      *) operands=$((operands + 1)) ;;
    esac
  done

  if [ -z "$subcommand" ]; then
    if [[ $cur == -* ]]; then
      _iglic_words "-h --help --version"
    else
      _iglic_words "$_iglic_subcommands"
    fi
    return
  fi
  [ -n "$(_iglic_options "$subcommand")" ] || return  # not a subcommand: nothing to offer

  # The value of the option before the cursor (not after a value such as "--psi2 -pi/4").
  if ! $after_separator && [[ " $(_iglic_options "$subcommand") " == *" $prev "* ]] &&
     { $split || ! _iglic_is_flag "$subcommand" "$prev"; }; then
    case $prev in
      -i | --input)
        if [ -n "$input_format" ]; then
          _iglic_files
        else
          _iglic_files $(_iglic_input_extensions "$subcommand")
        fi ;;
      -o | --output) _iglic_files $(_iglic_output_extensions "$subcommand" "$format") ;;
      --map) _iglic_files png svg pdf ;;
      *) _iglic_words "$(_iglic_option_values "$subcommand" "$prev")" ;;
    esac
    return
  fi

  if ! $after_separator && [[ $cur == -* ]]; then
    _iglic_words "$(_iglic_options "$subcommand")"
    return
  fi
  # The operand: plot, analyze, robust, plan and draw read one file; classify and chart
  # take none.
  if [ -n "$(_iglic_input_extensions "$subcommand")" ] && [ "$subcommand" != classify ] &&
     [ "$operands" -eq 0 ]; then
    if [ -n "$input_format" ]; then
      _iglic_files
    else
      _iglic_files $(_iglic_input_extensions "$subcommand")
    fi
  elif ! $after_separator; then
    _iglic_words "$(_iglic_options "$subcommand")"
  fi
}

complete -o bashdefault -o default -F _iglic iglic
