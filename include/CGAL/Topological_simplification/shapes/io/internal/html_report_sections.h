// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The HTML report's text: a run's JSON report (simplification_report() and
// what the tool adds) as escaped HTML tables. Keys that a report lacks are
// left out, so the sections serve the library's report and the tool's.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_HTML_REPORT_SECTIONS_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_HTML_REPORT_SECTIONS_H

#include <nlohmann/json.hpp>

#include <cstdio>
#include <string>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

inline std::string html_escape(const std::string& s)
{
  std::string out;
  out.reserve(s.size());
  for(char c : s)
    switch(c) {
    case '&': out += "&amp;"; break;
    case '<': out += "&lt;"; break;
    case '>': out += "&gt;"; break;
    case '"': out += "&quot;"; break;
    case '\'': out += "&#39;"; break;
    default: out += c;
    }
  return out;
}

// A value as text: strings as they are, numbers with at most 4 significant
// decimals, the rest as JSON.
inline std::string html_value(const nlohmann::json& v)
{
  if(v.is_string())
    return html_escape(v.get<std::string>());
  if(v.is_number_float()) {
    char s[64];
    std::snprintf(s, sizeof s, "%.4g", v.get<double>());
    return s;
  }
  if(v.is_boolean())
    return v.get<bool>() ? "yes" : "no";
  return html_escape(v.dump());
}

inline const nlohmann::json* html_find(const nlohmann::json& j, const char* key)
{
  if(!j.is_object())
    return nullptr;
  const auto it = j.find(key);
  return it == j.end() ? nullptr : &*it;
}

// The header: what was simplified, and whether it reached its target.
inline std::string html_report_header(const nlohmann::json& report, const std::string& title)
{
  std::string h = "<header><h1>" + html_escape(title) + "</h1>";
  if(const auto* success = html_find(report, "success"); success && success->is_boolean()) {
    if(success->get<bool>())
      h += "<span class=\"ok\">Target reached, output verified.</span>";
    else {
      h += "<span class=\"failed\">Failed.</span>";
      if(const auto* reason = html_find(report, "reason"); reason && reason->is_string() && !reason->empty())
        h += " " + html_escape(reason->get<std::string>());
    }
  }
  return h + "</header>\n";
}

// Betti numbers of the input, the target, the result and its mesh and volume.
inline std::string html_betti_table(const nlohmann::json& report)
{
  std::string t = "<h2>Betti numbers</h2><table><tr><th class=\"name\"></th><th>b0 components</th>"
                  "<th>b1 handles</th><th>b2 voids</th></tr>\n";
  const std::pair<const char*, const char*> rows[] = {
    {"input", "input"}, {"target", "target"}, {"achieved", "achieved"}, {"mesh", "output mesh"}, {"volume", "output volume"}};
  bool any = false;
  for(const auto& [key, name] : rows) {
    const auto* part = html_find(report, key);
    const auto* betti = part ? html_find(*part, "betti") : nullptr;
    if(!betti || !betti->is_array())
      continue;
    t += "<tr><td class=\"name\">" + std::string(name) + "</td>";
    for(const auto& b : *betti)
      t += "<td>" + (b.is_null() ? std::string("any") : html_value(b)) + "</td>";
    t += "</tr>\n";
    any = true;
  }
  if(!any)
    return "";
  t += "</table>\n";
  if(const auto* target = html_find(report, "target"))
    if(const auto* rule = html_find(*target, "rule"))
      t += "<p class=\"note\">Target rule: " + html_value(*rule) + "</p>\n";
  return t;
}

// A table of the scalar members of `object`, one row each.
inline std::string html_key_table(const std::string& heading, const nlohmann::json& object)
{
  if(!object.is_object() || object.empty())
    return "";
  std::string t = "<h2>" + html_escape(heading) + "</h2><table>\n";
  for(auto it = object.begin(); it != object.end(); ++it)
    if(!it.value().is_object() && !it.value().is_array())
      t += "<tr><td class=\"name\">" + html_escape(it.key()) + "</td><td>" + html_value(it.value()) + "</td></tr>\n";
  return t + "</table>\n";
}

// What changed, and the checks of the output mesh.
inline std::string html_changes_and_checks(const nlohmann::json& report)
{
  nlohmann::json changes = nlohmann::json::object();
  for(const char* key : {"iterations", "cuts", "fills", "maximal"})
    if(const auto* v = html_find(report, key))
      changes[key == std::string("cuts") ? "cells cut" : key == std::string("fills") ? "cells filled" : key] = *v;
  std::string s = html_key_table("Changes", changes);
  if(const auto* mesh = html_find(report, "mesh"))
    s += html_key_table("Output mesh and its checks", *mesh);
  if(const auto* volume = html_find(report, "volume"))
    s += html_key_table("Output volume", *volume);
  return s;
}

// Each iteration's counts and phase times.
inline std::string html_iterations_table(const nlohmann::json& report)
{
  const auto* its = html_find(report, "iteration_reports");
  if(!its || !its->is_array() || its->empty())
    return "";
  std::string t = "<h2>Iterations</h2><table><tr><th>iteration</th><th>active pairs</th><th>cuts chosen</th>"
                  "<th>fills chosen</th><th>cells cut</th><th>cells filled</th><th class=\"name\">seconds</th></tr>\n";
  for(const auto& it : *its) {
    const auto cell = [&](const char* key) {
      const auto* v = html_find(it, key);
      return "<td>" + (v ? html_value(*v) : std::string()) + "</td>";
    };
    std::string seconds;
    if(const auto* s = html_find(it, "seconds"); s && s->is_object())
      for(auto p = s->begin(); p != s->end(); ++p)
        seconds += (seconds.empty() ? "" : ", ") + html_escape(p.key()) + " " + html_value(p.value());
    t += "<tr>" + cell("iteration") + cell("active") + cell("selected_cuts") + cell("selected_fills") +
         cell("cells_cut") + cell("cells_filled") + "<td class=\"name\">" + seconds + "</td></tr>\n";
  }
  return t + "</table>\n";
}

// Warnings and failed checks, as lists.
inline std::string html_messages(const nlohmann::json& report)
{
  std::string s;
  for(const auto& [key, heading] : {std::pair<const char*, const char*>{"failures", "Failed checks"},
                                    std::pair<const char*, const char*>{"warnings", "Warnings"}}) {
    const auto* list = html_find(report, key);
    if(!list || !list->is_array() || list->empty())
      continue;
    s += "<h2>" + std::string(heading) + "</h2><ul>\n";
    for(const auto& m : *list)
      s += "<li>" + html_value(m) + "</li>\n";
    s += "</ul>\n";
  }
  return s;
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_HTML_REPORT_SECTIONS_H
