"$FAIRWAY" policy "$FIX/cases/campha_policy_strip_small.json" --format table
