#!/usr/bin/env bash
# derivcheck spot end to end: a true step under its assumption is within tolerance (exit 0),
# its one-edit twin without it is not (exit 1), each at the file:line:col of its '=' as check
# reports it; the output says "numeric" and "not a proof"; the JSON report parses and says the
# same; the same seed gives the same bytes, another seed other points; on the corpus it agrees
# with check's verdicts; a huge --points stops at the time budget in bounded memory; bad input
# is 65, an unknown block 2.
#   spot_cli_test.sh DERIVCHECK SOURCE_DIR
set -uo pipefail
derivcheck=$1 src=$2
run_timeout=60
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
unit="$src/derivations/rotation_unit.deriv"
cond="$src/derivations/pure_quaternions_conditional.deriv"

# 1. The axis-angle identity under |r| = 1: within tolerance, where check reports it.
run spot "$unit" --block axis_angle --points 5000 --report json="$tmp/a.json"
expect_rc 0 "axis_angle"
expect_in "✓ derivations/rotation_unit.deriv:98:38: numeric: within tolerance" "${out//$src\//}" "axis_angle"
expect_in "at 5000 points" "$out" "axis_angle"
expect_in "numeric evidence, not a proof" "$out" "axis_angle"
expect_in "assuming unit_axis" "$out" "axis_angle"
python3 - "$tmp/a.json" <<'EOF' || fail "the JSON report of axis_angle"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["kind"] == "numeric" and "not a proof" in j["note"], j
s = j["blocks"][0]["steps"][0]
assert s["within_tolerance"] and s["points"] == 5000 and s["line"] == 98 and s["column"] == 38, s
assert s["max_rel_difference"] <= 1e-9 and [p["name"] for p in s["worst_point"]] == ["theta", "r1", "r2", "r3"], s
r = [p["value"] for p in s["worst_point"][1:]]
assert abs(sum(x * x for x in r) - 1) < 1e-12, r  # the worst point satisfies the assumption
EOF

# 2. Its twin without the assumption: points off the sphere show the difference.
run spot "$unit" --block axis_angle_twin --points 200
expect_rc 1 "axis_angle_twin"
expect_in "rotation_unit.deriv:103:38: numeric: DIFFERS" "$out" "axis_angle_twin"
expect_in "(expect refuted" "$out" "axis_angle_twin"

# 3. Assumptions that need solving (cos(alpha) = dot(x, y) for alpha) and an inequality.
run spot "$cond" --block angle --points 2000
expect_rc 0 "angle"
expect_in "within tolerance" "$out" "angle"
run spot "$cond" --block angle_twin --points 200
expect_rc 1 "angle_twin"

# 4. Deterministic for a seed; another seed, other points.
run spot "$unit" --points 300 --seed 7; first=$out
run spot "$unit" --points 300 --seed 7
[ "$out" = "$first" ] || fail "the same seed gave different output"
run spot "$unit" --points 300 --seed 8
[ "$out" != "$first" ] || fail "another seed gave the same points"

# 5. On the whole corpus spot sees what check decides: every step of an accepted block within
#    tolerance, a difference in every one-edit twin (expect refuted).
for f in "$src"/derivations/*.deriv; do
  # an inequality is compared by how much it fails; a step whose premises the sampler cannot
  # meet (norm2(p) = 0) is marked "-", not compared, and is neither a pass nor a difference
  run spot "$f" --points 500
  # (a twin all of whose steps are "-" was not compared, and shows nothing either way)
  verdicts=$(awk '/^  (claim|derivation) / { twin = /expect refuted/; if (twin) seen[$2] = 0; name = $2 }
                  /numeric: / { if (twin && /✗/) seen[name] = 1; if (twin && /✓/) agreed[name] = 1
                                if (twin && /^      - /) skipped[name] = 1
                                if (!twin && /✗/) print "a step of " name " is not within tolerance" }
                  END { for (n in seen) if (!seen[n] && (agreed[n] || !skipped[n])) print "twin " n " shows no difference" }' <<<"$out")
  [ -z "$verdicts" ] || fail "$(basename "$f"): $verdicts"
done

# 5b. An inequality is compared by how much it fails, and says so; a premise that sets a sum of
#     squares to zero is not met by the sampler: that step is not compared, and not a failure.
run spot "$src/derivations/inequalities.deriv" --block cauchy_schwarz --block cauchy_schwarz_twin --points 200
expect_in "numeric: lhs <= rhs as max(0, lhs - rhs) = 0, within tolerance" "$out" "an inequality"
expect_in "numeric: lhs >= rhs as max(0, rhs - lhs) = 0, DIFFERS" "$out" "an inequality's twin"
run spot "$src/derivations/real_reasoning.deriv" --block null_quaternion --block cancel_scalar --points 200
expect_rc 0 "a step without an admissible point"
expect_in "no admissible point: assumption null sets a sum of squares to zero" "$out" "norm2(p) = 0"
expect_in "1 without an admissible point (not compared)" "$out" "the summary"

# 6. The budgets: a huge --points ends at the step's time budget, in memory that does not grow with
#    --points (the points are drawn and compared in batches), and says so.
start=$SECONDS
out=$( (ulimit -v 1000000; timeout "$run_timeout" "$derivcheck" spot "$unit" --block axis_angle \
         --points 4000000000 --step-timeout 0.5) 2>&1); rc=$?
[ $((SECONDS - start)) -le 20 ] || fail "4e9 points under a 0.5 s budget took $((SECONDS - start)) s"
expect_rc 0 "4e9 points in 1 GB of address space"
expect_in "the step's time budget ended the sampling" "$out" "the time budget"

# 7. Bad input is 65 with the diagnostic; an unknown block is a usage error.
printf 'real a\nclaim c:\n  a + = a\nend\n' > "$tmp/bad.deriv"
run spot "$tmp/bad.deriv"
expect_rc 65 "a parse error"
expect_in "bad.deriv:3:" "$err" "a parse error"
run spot "$tmp/missing.deriv"
expect_rc 65 "a missing file"
expect_in "[E501]" "$err" "a missing file"
run spot "$unit" --block no_such_block
expect_rc 2 "an unknown block"

finish spot
