#!/usr/bin/env bash
# Regenerates the pictures in maps/pictures/ from the scenario files (run from the repository root,
# after `mvn -q -B package -DskipTests`). The maps themselves come from
#   java -cp target/area-protection.jar org.areaprotection.scenario.MapMaker maps
set -euo pipefail
cd "$(dirname "$0")/.."
jar=target/area-protection.jar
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
java -jar "$jar" render --map maps/movingai/darkforest.map --frame 328,312,427,411 \
  --title "darkforest.map (512 x 512): the dark-forest crop" --png "$out/darkforest-crop.png"
java -jar "$jar" render --map maps/movingai/mysticisles.map --frame 24,300,123,399 \
  --title "mysticisles.map (512 x 512): the waterfront crop" --png "$out/mysticisles-crop.png"
