$FAIRWAY report -o r
