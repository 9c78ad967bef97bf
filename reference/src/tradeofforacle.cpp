// The oracle columns of tradeoff's rows.
#include "tradeofforacle.h"

namespace p9 {

std::map<int, ViewOracle> MeasureOracles(Renderer& renderer, const Camera& camera, const ReferenceView& reference,
                                         const std::vector<std::optional<CubeMips>>& cubes,
                                         const std::vector<std::optional<CubeMips>>& reference_cubes, const std::vector<int>& blends) {
  std::map<int, ViewOracle> out;
  std::vector<glm::vec3> origins;
  for (const LoadedCubemap& c : renderer.GetScene().Compiled().cubemaps) origins.push_back(glm::vec3(c.vpd.origin));
  for (int k : blends) {
    renderer.GetScene().SetBlend(k);
    const Image sample_origin = renderer.Render(camera, std::nullopt, false, nullptr, RenderOutput::kSampleOrigin).image;
    ViewOracle o;
    o.reflection = OracleReflection(reference.hits, sample_origin, origins, cubes).reflection;
    o.error = CompareReflection(o.reflection, reference.reflection, reference.mask);
    o.reference = CompareReflection(OracleReflection(reference.hits, sample_origin, origins, reference_cubes).reflection, reference.reflection,
                                    reference.mask);
    out.emplace(k, std::move(o));
  }
  renderer.GetScene().SetBlend(1);
  return out;
}

void AttachOracle(std::vector<TradeoffResult>& rows, std::size_t first, const std::map<int, ViewOracle>& oracles) {
  for (std::size_t i = first; i < rows.size(); ++i) {
    TradeoffResult& r = rows[i];
    const auto it = oracles.find(r.blend);
    if (it == oracles.end()) continue;
    r.oracle_psnr_db = it->second.error.psnr_db;
    r.oracle_gap_db = it->second.error.psnr_db - r.error.psnr_db;
    r.oracle_reference_size_psnr_db = it->second.reference.psnr_db;
    r.resolution_loss_db = it->second.reference.psnr_db - it->second.error.psnr_db;
  }
}

}  // namespace p9
