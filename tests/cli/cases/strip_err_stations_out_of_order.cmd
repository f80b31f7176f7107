"$FAIRWAY" ukc "$FIX/cases/bad_strip/stations_out_of_order.json"
