"$FAIRWAY" rao
