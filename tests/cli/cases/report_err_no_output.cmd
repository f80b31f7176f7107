$FAIRWAY report $FIX/report/campha_project.json
