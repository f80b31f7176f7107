$FAIRWAY report $FIX/report/campha_project.json -o r --wasm no_such_module.js
