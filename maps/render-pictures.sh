#!/usr/bin/env bash
# Regenerates the pictures in maps/pictures/ from the scenario files (run from the repository root,
# after `mvn -q -B package -DskipTests`). The maps themselves come from
#   java -cp target/area-protection.jar org.areaprotection.scenario.MapMaker maps
set -euo pipefail
cd "$(dirname "$0")/.."
jar=${JAR:-target/area-protection.jar}
out=maps/pictures
mkdir -p "$out"
for map in orthogonal-rooms ruins waterfront dark-forest; do
  for placement in overlap separated; do
    java -jar "$jar" render --scenario scenarios/paper.scenario --map-name "$map" --placement "$placement" \
      --png "$out/$map-$placement.png"
  done
done
java -jar "$jar" render --scenario scenarios/empty-side-by-side.scenario --png "$out/empty-side-by-side.png"
java -jar "$jar" render --scenario scenarios/empty-opposite.scenario --png "$out/empty-opposite.png"
# where the two crops were cut from (offsets as in org.areaprotection.scenario.MapMaker.CROPS)
# (the dark forest is the reduced map's window x 0-99, y 6-105 at 4.8:1: cells x 0-479, y 28-507 here)
java -jar "$jar" render --map maps/movingai/darkforest.map --frame 0,28,479,507 \
  --title "darkforest.map (512 x 512): the dark-forest crop, drawn at 4.8:1" --png "$out/darkforest-crop.png"
java -jar "$jar" render --map maps/movingai/mysticisles.map --frame 96,192,195,291 \
  --title "mysticisles.map (512 x 512): the waterfront crop, mirrored" --png "$out/mysticisles-crop.png"
