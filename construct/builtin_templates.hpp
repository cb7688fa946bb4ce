// hexcp — construct: the templates compiled into hexcp. CMakeLists.txt
// writes their definition (BUILD/generated/builtin_templates.cpp) from
// examples/data/templates/*.mesh at configure time.
#pragma once

namespace hexcp::construct {

struct BuiltinTemplateFile {
  const char* name;  ///< file name; null ends the list
  const char* text;  ///< the .mesh file
};
extern const BuiltinTemplateFile builtin_template_files[];

}  // namespace hexcp::construct
