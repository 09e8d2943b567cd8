#include "comparison_json.hpp"

#include <basinmesh/json_writer.hpp>

namespace basinmesh::compare {
namespace {

void labels_of(JsonWriter& w, const std::vector<std::size_t>& variants, const std::vector<std::string>& labels) {
  w.begin_array();
  for (const std::size_t v : variants) w.value(labels[v]);
  w.end_array();
}

// {"values": {label: value, ...}, "best": [label, ...]}; a value a report could not give is null.
void row_of(JsonWriter& w, const Row& row, const std::vector<std::string>& labels) {
  w.begin_object().key("values").begin_object();
  for (std::size_t v = 0; v < row.values.size(); ++v) w.key(labels[v]).value(row.values[v]);
  w.end_object().key("best");
  labels_of(w, row.best, labels);
  w.end_object();
}

void delta_of(JsonWriter& w, const PairedDelta& d, const std::vector<std::string>& labels) {
  w.begin_object().key("variant").value(labels[d.variant]).key("paired").value(d.paired);
  if (!d.paired) {
    w.key("reason").value(d.reason).end_object();
    return;
  }
  w.key("improved").value(d.improved).key("worsened").value(d.worsened).key("unchanged").value(d.unchanged);
  w.key("mean_gain").value(d.mean_gain).key("largest_gain").value(d.largest_gain);
  w.key("mean_loss").value(d.mean_loss).key("largest_loss").value(d.largest_loss);
  w.key("largest_loss_element");
  if (d.worsened)
    w.value(d.largest_loss_element);
  else
    w.null();
  w.end_object();
}

void missing_of(JsonWriter& w, const std::vector<MissingMetric>& missing, const std::vector<std::string>& labels) {
  w.begin_array();
  for (const auto& m : missing) {
    w.begin_object().key("name").value(m.name).key("missing_in");
    labels_of(w, m.missing_in, labels);
    w.end_object();
  }
  w.end_array();
}

}  // namespace

std::string comparison_json(const Comparison& c) {
  JsonWriter w;
  w.begin_object().key("variants").begin_array();
  for (const auto& l : c.labels) w.value(l);
  w.end_array().key("baseline").value(c.labels[c.baseline]);
  w.key("wins").begin_object();
  for (std::size_t v = 0; v < c.labels.size(); ++v) w.key(c.labels[v]).value(c.wins[v]);
  w.end_object().key("rows_with_a_winner").value(c.marked_rows);
  w.key("metrics").begin_array();
  for (const auto& m : c.metrics) {
    w.begin_object().key("name").value(m.name).key("unit").value(m.unit);
    w.key("better").value(to_string(m.direction)).key("statistics").begin_object();
    for (const auto& row : m.rows) {
      w.key(row.name);
      row_of(w, row, c.labels);
    }
    w.end_object().key("deltas").begin_array();
    for (const auto& d : m.deltas) delta_of(w, d, c.labels);
    w.end_array();
    if (m.histogram) {
      w.key("histogram").begin_object().key("low").value(m.histogram->low).key("high").value(m.histogram->high);
      w.key("counts").begin_object();
      for (std::size_t v = 0; v < c.labels.size(); ++v) {
        w.key(c.labels[v]).begin_array();
        for (const auto n : m.histogram->counts[v]) w.value(n);
        w.end_array();
      }
      w.end_object().end_object();
    }
    w.end_object();
  }
  w.end_array().key("missing_metrics");
  missing_of(w, c.missing_metrics, c.labels);
  w.key("scalars").begin_array();
  for (std::size_t s = 0; s < c.scalars.size(); ++s) {
    w.begin_object().key("name").value(c.scalars[s].name).key("better").value(to_string(c.scalar_directions[s]));
    w.key("row");
    row_of(w, c.scalars[s], c.labels);
    w.end_object();
  }
  w.end_array().key("missing_scalars");
  missing_of(w, c.missing_scalars, c.labels);
  w.end_object();
  return w.str() + "\n";
}

}  // namespace basinmesh::compare
