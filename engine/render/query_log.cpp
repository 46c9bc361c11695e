#include "render/query_log.h"

namespace glow {
namespace {
thread_local std::vector<LoggedQuery>* queryLog = nullptr;
}  // namespace

void logRayQueriesOfThisThread(std::vector<LoggedQuery>* log) { queryLog = log; }

void recordRayQuery(RayQuery kind, const Ray& ray) {
  if (queryLog) queryLog->push_back({kind, ray});
}

}  // namespace glow
