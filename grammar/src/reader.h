// Internal: typed reading of Value trees with precise errors.
//
// MapReader checks a map's keys against the allowed set up front (unknown key -> error with a
// "did you mean"), then hands out required and optional values. The scalar readers convert
// numbers, lengths (to mm) and angles (to rad) using the units of the file each value came from.
#pragma once

#include "document_store.h"

#include <Eigen/Core>

#include <initializer_list>
#include <string>
#include <vector>

namespace taskgrasp::grammar::detail {

struct ReadContext {
  DocumentStore& store;
  DiagnosticSink& sink;
};

class MapReader {
 public:
  MapReader(const Value& v, std::string what, std::vector<std::string> allowed);
  const Value* get(std::string_view key) const;
  const Value& require(std::string_view key) const;
  const Value& value() const { return v_; }

 private:
  const Value& v_;
  std::string what_;
};

std::string read_string(const Value& v, const std::string& what);
/// A name that becomes part of the equation system's variable names (links, joints, angles,
/// patches): letters, digits, '_' and '.', starting with a letter or '_'.
std::string read_identifier(const Value& v, const std::string& what);
double read_number(const Value& v, const std::string& what);
int read_int(const Value& v, const std::string& what);
bool read_bool(const Value& v, const std::string& what);
double read_length(const Value& v, const ReadContext& ctx, const std::string& what);
double read_angle(const Value& v, const ReadContext& ctx, const std::string& what);
/// A direction: three unitless numbers.
Eigen::Vector3d read_vector(const Value& v, const std::string& what);
/// A point: three lengths.
Eigen::Vector3d read_point(const Value& v, const ReadContext& ctx, const std::string& what);
const Value& require_sequence(const Value& v, const std::string& what);

/// Allowed keys per element, shared with the schema test.
const std::vector<std::pair<std::string, std::vector<std::string>>>& key_table();
std::vector<std::string> keys_of(const std::string& element);

}  // namespace taskgrasp::grammar::detail
