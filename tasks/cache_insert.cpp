/*
 * cache_insert.cpp: see cache_insert.h.
 */
#include "tasks/cache_insert.h"

#include <algorithm>

namespace icr {

float clamp_record_radius(const PassContext& pass, Record& r, float chain_length) {
  const RenderSettings& s = pass.shading.settings;
  float radius = r.radius;
  const Vec3 grad(luminance({r.trans_grad[0].x, r.trans_grad[1].x, r.trans_grad[2].x}),
                  luminance({r.trans_grad[0].y, r.trans_grad[1].y, r.trans_grad[2].y}),
                  luminance({r.trans_grad[0].z, r.trans_grad[1].z, r.trans_grad[2].z}));
  const float grad_len = length(grad), e = luminance(r.irradiance);
  if (grad_len > 0 && e > 0) radius = std::min(radius, e / grad_len);
  float pixel = pass.shading.camera.pixel_footprint(r.position);
  if (chain_length > 0) pixel = std::max(pixel, pass.shading.camera.pixel_footprint_at(chain_length));
  const float accuracy = s.accuracy_in_use();
  const float influence = std::clamp(accuracy * radius, s.min_spacing_px * pixel, s.max_spacing_px * pixel);
  r.radius = influence / accuracy;
  // Where the image-space minimum made the radius larger than the gradient allows, shrink the
  // gradient instead, so extrapolating across the record's reach never more than doubles E
  // (an unscaled gradient there turns into single bright pixels at corners).
  if (grad_len > 0 && grad_len * r.radius > e) {
    const float scale = e / (grad_len * r.radius);
    for (int c = 0; c < 3; ++c) r.trans_grad[c] *= scale;
  }
  return influence;
}

RadiusFloor image_radius_floor(const PassContext& pass) {
  const RenderSettings& s = pass.shading.settings;
  const float px_per_accuracy = s.min_spacing_px / s.accuracy_in_use();
  const Camera* camera = &pass.shading.camera;
  return [camera, px_per_accuracy](Vec3 p) { return px_per_accuracy * camera->pixel_footprint(p); };
}

void cache_insert(const PassContext& pass, Record& record, float chain_length) {
  clamp_record_radius(pass, record, chain_length);
  if (!pass.shading.settings.gradients)
    for (int c = 0; c < 3; ++c) record.rot_grad[c] = record.trans_grad[c] = Vec3(0);
  if (pass.tile_records) pass.tile_records->add(record);  // published (and clamped) at the pass's end
  else if (pass.shading.settings.neighbour_clamp) pass.cache->insert_clamped(record, image_radius_floor(pass));
  else pass.cache->insert(record);
}

}  // namespace icr
