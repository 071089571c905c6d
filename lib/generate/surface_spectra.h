// Spectral albedos of the generated scene's natural surfaces, copied from the CSV files in
// assets/data/surface/ (each names its source; tests/town_generator_test.cpp checks that
// these copies equal the files): bare loam and grass of Feister & Grewe (1995),
// Photochem. Photobiol. 62:736 (290-800 nm), and Kentucky bluegrass of Bowker et al.
// (1985), NASA RP-1139 (420-2260 nm), all via libRadtran 2.0.2 data/albedo.
#pragma once

#include <vector>

namespace plenoscene {

struct AlbedoTable {
  const char* source;
  const std::vector<double>& wavelengths_nm;
  const std::vector<double>& albedo;
};

AlbedoTable loamAlbedo();       // Feister & Grewe 1995, loam.dat
AlbedoTable grassAlbedo();      // Feister & Grewe 1995, gras.dat
AlbedoTable bluegrassAlbedo();  // Bowker et al. 1985, kentucky_blue_grass.dat

}  // namespace plenoscene
