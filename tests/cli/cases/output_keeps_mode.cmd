printf x > $OUT/a.json && chmod 640 $OUT/a.json && $FAIRWAY spectrum $FIX/cases/pm_hs2_tz8.json -o $OUT/a.json && stat -c %a $OUT/a.json && ls $OUT
