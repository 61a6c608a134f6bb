#!/usr/bin/env bash
# Make Debian 12's ParaView 5.11 CMake package usable for building plugins.
#
# paraview-dev's CMake files point at files that only python3-paraview ships
# (Python modules, pvpython, the wrapping hierarchy files), and python3-paraview
# cannot be installed beside python3-vtk9 (both own vtkmodules). So: unpack
# python3-paraview into OUT/python3-paraview (no install), copy the CMake package
# to OUT/paraview-5.11 with its prefix fixed to /usr and those paths redirected
# to the unpacked files, and print the folder to pass as -DParaView_DIR.
# A ParaView SDK from paraview.org needs none of this.
#
# usage: prepare-debian-paraview.sh OUT
set -euo pipefail
OUT=$(mkdir -p "$1" && cd "$1" && pwd)
SOURCE=/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11
UNPACKED=$OUT/python3-paraview
COPY=$OUT/paraview-5.11

if [ ! -d "$UNPACKED/usr" ]; then
  (cd "$OUT" && rm -f python3-paraview_*.deb && apt-get download python3-paraview >/dev/null 2>&1)
  dpkg -x "$OUT"/python3-paraview_*.deb "$UNPACKED"
  rm -f "$OUT"/python3-paraview_*.deb
fi

rm -rf "$COPY"
cp -r "$SOURCE" "$COPY"
find "$COPY" -name '*.cmake' -print0 | while IFS= read -r -d '' file; do
  original=$SOURCE/${file#"$COPY"/}
  # Prefixes are computed from the file's own location: compute them from the
  # original's, so that they are /usr again. Includes of siblings stay in the copy.
  sed -i \
    -e "s|get_filename_component(_IMPORT_PREFIX \"\${CMAKE_CURRENT_LIST_FILE}\" PATH)|get_filename_component(_IMPORT_PREFIX \"$original\" PATH)|" \
    -e "s|set(_vtk_module_import_prefix \"\${CMAKE_CURRENT_LIST_DIR}\")|set(_vtk_module_import_prefix \"$(dirname "$original")\")|" \
    -e "s|\"\${CMAKE_CURRENT_LIST_DIR}/\.\./|\"$(dirname "$original")/../|g" \
    -e "s|\${_IMPORT_PREFIX}/lib/python3/dist-packages|$UNPACKED/usr/lib/python3/dist-packages|g" \
    -e "s|\${_IMPORT_PREFIX}/bin/pvpython|$UNPACKED/usr/bin/pvpython|g" \
    -e "s|\${_vtk_module_import_prefix}/lib/x86_64-linux-gnu/vtk/hierarchy|$UNPACKED/usr/lib/x86_64-linux-gnu/vtk/hierarchy|g" \
    "$file"
done
echo "$COPY"
