# Writes OUTPUT, a C++ file defining agtrack::embeddedDefaultConfig() with INPUT's text.
file(READ ${INPUT} content)
set(delim "agtrack_ini")
file(WRITE ${OUTPUT} "// Generated from config/default.ini; do not edit.\n"
  "#include <string_view>\nnamespace agtrack {\n"
  "std::string_view embeddedDefaultConfig() {\n"
  "  static constexpr std::string_view kText = R\"${delim}(${content})${delim}\";\n"
  "  return kText;\n}\n}  // namespace agtrack\n")
