// The products of a run's stages (simulate/stage.h), each held in RunState.
#pragma once

namespace plenoscene {

// What the stages of a run make (each held in RunState).
enum class Product {
  Tracer,              // the Embree scene
  Plan,                // the effects planner: ray filters, the shadow-ray list
  DirectIrradiance,    // E_dir (2)
  SkyIrradiance,       // E_sky (5) and the sky visibility V
  Background,          // E_bkg (6)-(12) and the transport matrix
  IncidentIrradiance,  // E_in (1) and the planner's report of every effect
  OutgoingRadiance,    // (13) toward any direction
  ViewRadiance,        // L_o toward the scene's view directions
  Lobes,               // the store's lobes per voxel
  LobeError,           // their reconstruction error
  Sheets,              // the store's surface: triangles and radiance sheets
  SpectralBasis,       // the basis the store keeps many-channel lobes in
  BandFields,          // the outputs integrated over the sensor bands
};

const char* nameOf(Product product);

}  // namespace plenoscene
