// Temporary translation unit (replaced by the sandbox sources).
namespace stringnet {}
