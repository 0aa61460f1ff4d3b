# Sourced by the bench scripts that plan one library part alone in the bin.
# part_scene SIM DIR ID SEED: makes DIR a scene of part ID dropped by fitgrasp-sim (SIM) with
# SEED, unless DIR/scene.json already names that seed (then the scene is reused as it is).
part_scene() {
  local sim="$1" dir="$2" id="$3" seed="$4" made_with
  made_with="$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["seed"])' "$dir/scene.json" 2>/dev/null || true)"
  if [ "$made_with" != "$seed" ]; then
    rm -rf "$dir"
    "$sim" --out "$dir" --ids "$id" --objects 1 --seed "$seed" --quiet
  fi
}
