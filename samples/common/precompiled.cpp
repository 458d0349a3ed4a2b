// The translation unit that builds the precompiled header the programs' units share (top-level
// CMakeLists.txt, tdflutter_programs_pch).
