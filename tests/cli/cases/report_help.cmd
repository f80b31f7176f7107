$FAIRWAY report --help
