/*
 * cache.cpp: variant selection (see cache.h).
 */
#include "cache/cache.h"

#include "core/error.h"

namespace icr {

CacheVariant parse_cache_variant(const std::string& name) {
  if (name == "tra") return CacheVariant::tra;
  if (name == "lck") return CacheVariant::lck;
  if (name == "lw") return CacheVariant::lw;
  if (name == "wf") return CacheVariant::wf;
  fail("unknown cache variant '" + name + "' (expected tra, lck, lw or wf)");
}

const char* variant_name(CacheVariant v) {
  switch (v) {
    case CacheVariant::tra: return "tra";
    case CacheVariant::lck: return "lck";
    case CacheVariant::lw: return "lw";
    case CacheVariant::wf: return "wf";
  }
  return "?";
}

int max_threads(CacheVariant v) { return v == CacheVariant::tra ? 1 : 0; }

void check_threads(CacheVariant v, int threads, const std::string& context, const std::string& fix) {
  if (max_threads(v) && threads > max_threads(v)) fail(context + "the traditional cache is single-threaded; " + fix);
}

std::unique_ptr<IrradianceCache> make_cache(CacheVariant variant, const CacheConfig& config) {
  switch (variant) {
    case CacheVariant::tra: return make_tra_cache(config);
    case CacheVariant::lck: return make_lck_cache(config);
    case CacheVariant::lw: return make_lw_cache(config);
    case CacheVariant::wf: return make_wf_cache(config);
  }
  return nullptr;
}

uint64_t lost_records(const Octree& tree) {
  const uint64_t reachable = tree.records_reachable();
  const uint64_t reserved = tree.records_reserved();
  return reserved > reachable ? reserved - reachable : 0;
}

}  // namespace icr
