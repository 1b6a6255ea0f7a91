// Temporary translation unit so that the render library configures before its sources exist.
// The render module replaces this file.
namespace stringnet::render {}
