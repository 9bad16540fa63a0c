// SPDX-License-Identifier: BSD-3-Clause
#include "MetricBaseline.h"
#include "TestData.h"

#include "vtk_jsoncpp.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace solt_test
{
MetricComparison CompareWithMetricBaseline(
  const std::map<std::string, double>& measured, const std::string& name)
{
  MetricComparison result;
  const std::string path = BaselinePath(name + ".json");
  Json::Value root;
  bool haveBaseline = false;
  {
    std::ifstream in(path);
    if (in)
    {
      Json::CharReaderBuilder builder;
      std::string errors;
      haveBaseline = Json::parseFromStream(builder, in, &root, &errors);
      if (!haveBaseline)
      {
        result.Message = "cannot parse " + path + ": " + errors;
        return result;
      }
    }
  }
  const char* update = std::getenv("SOLT_UPDATE_BASELINES");
  if ((update && std::string(update) == "1") || !haveBaseline)
  {
    Json::Value out;
    for (const auto& m : measured)
    {
      Json::Value entry;
      const Json::Value& old = root["metrics"][m.first];
      entry["value"] = m.second;
      entry["abs_tol"] = old.isMember("abs_tol") ? old["abs_tol"] : Json::Value(0.0);
      entry["rel_tol"] =
        old.isMember("rel_tol") ? old["rel_tol"] : Json::Value(DefaultRelativeTolerance);
      out["metrics"][m.first] = entry;
    }
    std::ofstream file(path);
    Json::StreamWriterBuilder writer;
    writer["indentation"] = "  ";
    file << Json::writeString(writer, out) << "\n";
    result.Passed = haveBaseline; // a missing baseline is a failure, even once written
    result.Message = (haveBaseline ? "metric baseline rewritten: " : "baseline missing, written: ") + path;
    return result;
  }

  const Json::Value& metrics = root["metrics"];
  std::ostringstream msg;
  for (const auto& key : metrics.getMemberNames())
  {
    const Json::Value& entry = metrics[key];
    const double expected = entry["value"].asDouble();
    const double tol = std::max(entry.get("abs_tol", 0.0).asDouble(),
      entry.get("rel_tol", 0.0).asDouble() * std::fabs(expected));
    auto it = measured.find(key);
    std::ostringstream line;
    if (it == measured.end())
    {
      line << key << ": in the baseline but not measured";
      result.Failures.push_back(line.str());
    }
    else if (!(std::fabs(it->second - expected) <= tol))
    {
      line << key << ": measured " << it->second << ", baseline " << expected << " +- " << tol;
      result.Failures.push_back(line.str());
    }
    msg << key << " = " << (it == measured.end() ? NAN : it->second) << " (baseline " << expected
        << " +- " << tol << ")\n";
  }
  for (const auto& m : measured)
  {
    if (!metrics.isMember(m.first))
    {
      result.Failures.push_back(m.first + ": measured but not in the baseline " + path);
    }
  }
  result.Passed = result.Failures.empty();
  for (const auto& f : result.Failures)
  {
    msg << "FAIL " << f << "\n";
  }
  result.Message = msg.str();
  return result;
}
}
