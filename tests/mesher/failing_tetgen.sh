#!/bin/sh
# A TetGen that fails as TetGen 1.5.0 can on a whole part of the fault bands (an assertion in its
# boundary recovery) and meshes the part's single layers, with the real tetgen; with
# BASINMESH_TEST_TETGEN_FAILS=always it fails on those too. assemblers.columns' fall-back to
# layer-by-layer fills is tested with it. Arguments: the switches, then the .poly file.
case "$2" in
  *_layer*) [ "$BASINMESH_TEST_TETGEN_FAILS" = always ] || exec tetgen "$@" ;;
esac
echo "tetgen: tetgen.cxx:19394: int tetgenmesh::addsteiner4recoversegment(tetgenmesh::face*, int): Assertion \`0' failed."
exit 134
