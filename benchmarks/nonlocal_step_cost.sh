#!/bin/sh
# Cost per time step: granularEKT (tutorials/nonLocal/inclinedPlane) vs granularMuI EKTtable
# (tutorials/inclinedPlane/pimpleFoam), 64 cells, 2000 steps from rest, no function objects,
# 3 repeats each; prints ExecutionTime per run and the load. Needs . bin/ektfoam-env.
#   benchmarks/nonlocal_step_cost.sh [WORKDIR]
root=$(cd "$(dirname "$0")/.." && pwd)
work=${1:-$(mktemp -d)}
mkdir -p "$work"
uptime
for model in local nonlocal
do
    for rep in 1 2 3
    do
        d=$work/$model
        rm -rf "$d"
        if [ $model = local ]
        then
            cp -r "$root/tutorials/inclinedPlane/pimpleFoam" "$d"
        else
            cp -r "$root/tutorials/nonLocal/inclinedPlane" "$d"
        fi
        cd "$d" || exit 1
        awk 'BEGIN { t = 25; g = 9.81; h = 0.02; ny = 64; r = t*atan2(0, -1)/180
            k = int(ny/2); yc = (k + 0.5)*h/ny
            printf "theta %.10g;\ng %.10g;\nSu (%.10g %.10g 0);\n", t, g, g*sin(r), -g*cos(r)
            printf "pRefPoint (%.10g %.10g %.10g);\npRefValue %.10g;\n", h/2, yc, h/2, g*cos(r)*(h - yc) }' \
            > constant/slope
        cp -r 0.orig 0
        blockMesh > log.blockMesh 2>&1 || exit 1
        sed -i '/^functions/,$d; s/^endTime .*/endTime 2;/' system/controlDict
        pimpleFoam > log.pimpleFoam 2>&1 || { echo "pimpleFoam failed in $d"; exit 1; }
        echo "$model $rep $(grep ExecutionTime log.pimpleFoam | tail -1)"
    done
done
uptime
