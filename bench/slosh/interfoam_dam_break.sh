#!/bin/bash
# Runs OpenFOAM interFoam v1912 (Debian `openfoam`) on the obstacle-free dam break of
# docs/reference/openfoam-baseline.md 3.4: column a x 2a (a = 0.146 m) in a 4a x 4a box on N x N cells,
# to END_TIME seconds, maxCo 1, output only at the end, front from per-step probes on the bottom row.
# Usage: interfoam_dam_break.sh N END_TIME WORKDIR [TOP [SIGMA [MAXCO]]]
#   TOP: open (default: the tutorial's atmosphere patch, totalPressure) or wall (closed lid, no-slip, like
#   fsdyn's box); SIGMA: surface tension, N/m (default 0.07, the tutorial's); MAXCO: maxCo and maxAlphaCo
#   (default 1, the tutorial's).
# Prints "step_count S", "wall_seconds W" and lines "front t T Z" (T = t sqrt(2g/a), Z = x/a).
set -e
set +u
N=$1; END=$2; WORK=$3; TOP=${4:-open}; SIGMA=${5:-0.07}; MAXCO=${6:-1}
TUT=$(find /usr/share/doc/openfoam-examples /usr/share/openfoam -path '*laminar/damBreak/damBreak' -type d 2>/dev/null | head -1)
[ -n "$TUT" ] || { echo "no damBreak tutorial (apt-get install openfoam-examples)" >&2; exit 2; }
set +e; . "$(dpkg -L openfoam | grep "etc/bashrc$")" > /dev/null 2>&1; set -e
rm -rf "$WORK"; mkdir -p "$WORK"; cp -r "$TUT"/. "$WORK"/; cd "$WORK"
find . -name '*.gz' -exec gunzip -f {} \;
cp 0/alpha.water.orig 0/alpha.water
cat > system/blockMeshDict <<EOD
FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }
scale 0.146;
vertices ( (0 0 0) (4 0 0) (4 4 0) (0 4 0) (0 0 0.1) (4 0 0.1) (4 4 0.1) (0 4 0.1) );
blocks ( hex (0 1 2 3 4 5 6 7) ($N $N 1) simpleGrading (1 1 1) );
edges ();
boundary (
  leftWall { type wall; faces ((0 4 7 3)); }
  rightWall { type wall; faces ((1 2 6 5)); }
  lowerWall { type wall; faces ((0 1 5 4)); }
  atmosphere { type patch; faces ((3 7 6 2)); }
  defaultFaces { type empty; faces ((0 3 2 1) (4 5 6 7)); }
);
EOD
sed -i "s/box (0 0 -1) (0.1461 0.292 1);/box (0 0 -1) (0.146 0.292 1);/" system/setFieldsDict
DX=$(awk -v n=$N 'BEGIN{printf "%.8g", 0.584/n}')
PROBES=$(awk -v n=$N -v dx=$DX 'BEGIN{for(i=0;i<n;i++) printf "(%.8g %.8g 0.0073) ", (i+0.5)*dx, 0.5*dx}')
sed -i "s/^endTime .*/endTime         $END;/; s/^writeInterval .*/writeInterval   $END;/" system/controlDict
sed -i '/^functions/,$d' system/controlDict
cat >> system/controlDict <<EOD
functions { front { type probes; libs (sampling); writeControl timeStep; writeInterval 1;
  fields (alpha.water); probeLocations ( $PROBES ); } }
EOD
sed -i "s/^sigma .*/sigma            $SIGMA;/" constant/transportProperties
sed -i "s/^maxCo .*/maxCo           $MAXCO;/; s/^maxAlphaCo .*/maxAlphaCo      $MAXCO;/" system/controlDict
if [ "$TOP" = wall ]; then
  sed -i "s/atmosphere { type patch;/atmosphere { type wall;/" system/blockMeshDict
  perl -0pi -e 's/atmosphere\s*\{[^}]*\}/atmosphere { type noSlip; }/' 0/U
  perl -0pi -e 's/atmosphere\s*\{[^}]*\}/atmosphere { type fixedFluxPressure; value uniform 0; }/' 0/p_rgh
  perl -0pi -e 's/atmosphere\s*\{[^}]*\}/atmosphere { type zeroGradient; }/' 0/alpha.water
  # A closed box has no pressure level: fix it in one cell.
  perl -0pi -e 's/PIMPLE\s*\{/PIMPLE\n{\n    pRefCell 0;\n    pRefValue 0;/' system/fvSolution
fi
blockMesh > log.blockMesh 2>&1
setFields > log.setFields 2>&1
T0=$(date +%s.%N)
interFoam > log.interFoam 2>&1
T1=$(date +%s.%N)
echo "step_count $(grep -c '^Time = ' log.interFoam)"
echo "cpu_seconds $(grep ExecutionTime log.interFoam | tail -1 | awk '{print $3}')"
echo "wall_seconds $(awk -v a=$T0 -v b=$T1 'BEGIN{print b-a}')"
awk -v dx=$DX '!/^#/{l=0; for(i=2;i<=NF;i++) if($i>=0.5) l=i-1; print "front", $1, $1*11.592, l*dx/0.146}' \
  postProcessing/front/0/alpha.water
