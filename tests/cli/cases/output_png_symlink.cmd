ln -s t.png $OUT/l.png && $FAIRWAY chart spectrum $FIX/cases/pm_hs2_tz8.json -o $OUT/l.png && test -L $OUT/l.png && test -s $OUT/t.png && ls $OUT
