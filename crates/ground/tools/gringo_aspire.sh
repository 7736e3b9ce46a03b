#!/bin/sh
# Grounds with clingo (python3 -m clingo --mode=gringo) and solves the aspif with aspire
# (aspire --mode=clasp), so that the conformance runner checks aspire's solver alone:
#   python3 /work/shared/conformance/run.py --solver 'crates/ground/tools/gringo_aspire.sh'
# Files (*.lp), -c/--const and -W options go to the grounder; everything else to aspire.
# ASPIRE overrides the solver binary (default: /work/target-grounder2/release/aspire).
A=${ASPIRE:-/work/target-grounder2/release/aspire}
gargs=""
cargs=""
while [ $# -gt 0 ]; do
  case "$1" in
    *.lp) gargs="$gargs $1" ;;
    -c) gargs="$gargs -c $2"; shift ;;
    --const=*|-W*) gargs="$gargs $1" ;;
    *) cargs="$cargs $1" ;;
  esac
  shift
done
tmp=$(mktemp)
python3 -m clingo --mode=gringo $gargs > "$tmp"
rc=$?
if [ $rc -ne 0 ]; then
  # As clingo: a program rejected by the grounder has the result UNKNOWN.
  rm -f "$tmp"; echo "UNKNOWN"; exit $rc
fi
$A --mode=clasp $cargs "$tmp"
rc=$?
rm -f "$tmp"
exit $rc
