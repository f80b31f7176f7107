mkdir r && echo keep > r/mine.txt && $FAIRWAY report $FIX/report/campha_project.json -o r --no-whatif; rc=$?; cat r/mine.txt >&2; rm -rf r; exit $rc
