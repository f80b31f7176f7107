$FAIRWAY optimize $FIX/campha/case.json --threads 2 --csv nodir/x.csv -o x.json
