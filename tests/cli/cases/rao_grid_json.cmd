"$FAIRWAY" rao "$FIX/cases/strip_small.json" --speeds-kn 0,15 --headings-deg 120,180 --depth-m 14,deep -o - --format json
