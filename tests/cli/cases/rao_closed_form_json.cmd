"$FAIRWAY" rao "$FIX/cases/campha_bulk65k.json" --depth-m 16.3 -o - --format json
