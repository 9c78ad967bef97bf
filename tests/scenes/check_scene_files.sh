#!/bin/sh
# check_scene_files.sh PARALLAX9 GAME_DIR FILE...: for each map (.vmf) or model (.obj), every
# material it names (a side's "material", a model's `usemtl`) resolves in GAME_DIR through
# `parallax9 material`, the material's $basetexture has a PNG under GAME_DIR/materials/, and every
# prop "model" a map names exists under GAME_DIR. Prints "ok: ..." when all do.
set -u
tool=$1
game=$2
shift 2
status=0
materials=0
models=0
for file in "$@"; do
  case $file in
    *.vmf)
      names=$(grep -o '"material" "[^"]*"' "$file" | cut -d'"' -f4 | sort -u)
      props=$(grep -o '"model" "[^"]*"' "$file" | cut -d'"' -f4 | sort -u) ;;
    *.obj)
      names=$(sed -n 's/^usemtl  *//p' "$file" | sort -u)
      props= ;;
    *)
      echo "$file: not a .vmf or .obj file"
      exit 2 ;;
  esac
  for name in $names; do
    materials=$((materials + 1))
    if ! out=$("$tool" material "$name" --game "$game" --json 2>&1); then
      echo "$file: material $name does not resolve: $out"
      status=1
      continue
    fi
    # The first "$basetexture" is the parameter as written ("params"); the second, under "textures",
    # is the file it resolved to.
    texture=$(printf '%s\n' "$out" | sed -n 's/^ *"\$basetexture": "\([^"]*\)".*/\1/p' | head -n 1)
    if [ -z "$texture" ]; then
      echo "$file: material $name has no \$basetexture"
      status=1
    elif [ ! -f "$game/materials/$texture.png" ]; then
      echo "$file: material $name: texture $game/materials/$texture.png is missing"
      status=1
    fi
  done
  for model in $props; do
    models=$((models + 1))
    if [ ! -f "$game/$model" ]; then
      echo "$file: model $game/$model is missing"
      status=1
    fi
  done
done
[ $status -eq 0 ] && echo "ok: $materials materials, $models models"
exit $status
