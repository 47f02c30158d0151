#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# `seabem run --list-cards`: exits 0 without a deck and prints every card docs/deck.md lists (with an
# example) and the AQWA cards; `seabem run` without a deck and without --list-cards is still an error.
set -u
seabem=$1
source_dir=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0

"$seabem" run --list-cards >"$tmp/out" 2>"$tmp/err"
rc=$?
[ $rc -eq 0 ] || { echo "FAIL: --list-cards exit code $rc"; cat "$tmp/err"; fails=$((fails+1)); }
cards=$(sed -n 's/^| `\([A-Z]*\)` |.*/\1/p' "$source_dir/docs/deck.md")
[ -n "$cards" ] || { echo "FAIL: no cards found in docs/deck.md"; fails=$((fails+1)); }
for card in $cards; do
  grep -q "^$card " "$tmp/out" || { echo "FAIL: --list-cards does not list $card"; fails=$((fails+1)); }
  grep -q "^      e\.g\. $card" "$tmp/out" || { echo "FAIL: --list-cards gives no example of $card"; fails=$((fails+1)); }
done
for deck in "0" "1 COOR" "2 ELMn" "3 MATE" "4 GEOM" "5 GLOB" "6 FDRn" "7 WFSn"; do
  grep -q "^--- AQWA deck $deck " "$tmp/out" || { echo "FAIL: --list-cards has no AQWA deck $deck"; fails=$((fails+1)); }
done
grep -q "^      DPTH       50\.$" "$tmp/out" || { echo "FAIL: the AQWA DPTH example is not in its columns"; fails=$((fails+1)); }

"$seabem" run >"$tmp/out" 2>"$tmp/err"
rc=$?
if [ $rc -eq 0 ] || [ $rc -ge 128 ]; then echo "FAIL: run without a deck: exit code $rc"; fails=$((fails+1)); fi
grep -q "deck is required" "$tmp/err" || { echo "FAIL: run without a deck does not say so:"; cat "$tmp/err"; fails=$((fails+1)); }

echo "cli_list_cards: $fails failed"
[ $fails -eq 0 ]
