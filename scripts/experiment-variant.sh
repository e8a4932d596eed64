# Sourced by the scripts/reproduce-*.sh scripts.
# experiment_variant BASE DIR NAME KEY=VALUE...: BASE with those top-level keys replaced (or
# appended), written as DIR/NAME.yaml; prints the file's path.
experiment_variant() {
  local base="$1" dir="$2" name="$3"; shift 3
  local file="$dir/$name.yaml"
  mkdir -p "$dir"
  cp "$base" "$file.tmp"
  for pair in "$@"; do
    if grep -q "^${pair%%=*}:" "$file.tmp"; then
      sed -i "s|^${pair%%=*}:.*|${pair%%=*}: ${pair#*=}|" "$file.tmp"
    else
      echo "${pair%%=*}: ${pair#*=}" >> "$file.tmp"
    fi
  done
  mv "$file.tmp" "$file"
  echo "$file"
}
