"$FAIRWAY" rao --help
