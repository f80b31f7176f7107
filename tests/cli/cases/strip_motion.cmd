"$FAIRWAY" motion "$FIX/cases/strip_small.json" --segment 1
