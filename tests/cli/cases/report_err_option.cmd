$FAIRWAY report $FIX/report/campha_project.json -o r --replications 0
