# Sourced by the scripts that compare laws (compare-laws, robustness, depth-modes): the law
# variants of the registry, from `PMVS laws` (the name, a tab, its --set lines).
#   read_law_variants PMVS WHO
# fills law_variants (the names, in the registry's order), law_defaults (the laws at their
# defaults, the variants named after their law) and variant_sets[NAME] (its --set lines,
# space-separated); exits 2 with "WHO: ..." when PMVS fails or lists nothing.
read_law_variants() {
  local pmvs="$1" who="$2" listing name sets
  listing=$("$pmvs" laws) || { echo "$who: $pmvs laws failed" >&2; exit 2; }
  declare -gA variant_sets=()
  law_variants=() law_defaults=()
  while IFS=$'\t' read -r name sets; do
    [[ -n "$name" ]] || continue
    law_variants+=("$name")
    variant_sets[$name]="$sets"
    if [[ "${sets%% *}" = "servo.law=$name" ]]; then law_defaults+=("$name"); fi
  done <<< "$listing"
  [[ ${#law_variants[@]} -gt 0 ]] || { echo "$who: $pmvs laws listed no law" >&2; exit 2; }
}

# The law a variant runs: its first --set line, servo.law=LAW.
law_of_variant() {
  local first=${variant_sets[$1]%% *}
  echo "${first#servo.law=}"
}
