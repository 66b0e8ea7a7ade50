#include "tessera/mol/structure/element.hpp"

#include <array>
#include <cctype>
#include <string>

namespace tessera::mol {
namespace {

constexpr std::array<const char*, max_atomic_number + 1> kSymbols = {
    "X",  "H",  "He", "Li", "Be", "B",  "C",  "N",  "O",  "F",  "Ne", "Na", "Mg", "Al", "Si", "P",
    "S",  "Cl", "Ar", "K",  "Ca", "Sc", "Ti", "V",  "Cr", "Mn", "Fe", "Co", "Ni", "Cu", "Zn", "Ga",
    "Ge", "As", "Se", "Br", "Kr", "Rb", "Sr", "Y",  "Zr", "Nb", "Mo", "Tc", "Ru", "Rh", "Pd", "Ag",
    "Cd", "In", "Sn", "Sb", "Te", "I",  "Xe", "Cs", "Ba", "La", "Ce", "Pr", "Nd", "Pm", "Sm", "Eu",
    "Gd", "Tb", "Dy", "Ho", "Er", "Tm", "Yb", "Lu", "Hf", "Ta", "W",  "Re", "Os", "Ir", "Pt", "Au",
    "Hg", "Tl", "Pb", "Bi", "Po", "At", "Rn", "Fr", "Ra", "Ac", "Th", "Pa", "U",  "Np", "Pu", "Am",
    "Cm", "Bk", "Cf", "Es", "Fm", "Md", "No", "Lr", "Rf", "Db", "Sg", "Bh", "Hs", "Mt", "Ds", "Rg",
    "Cn", "Nh", "Fl", "Mc", "Lv", "Ts", "Og"};

// Jmol CPK colours (0xRRGGBB), index = atomic number; 0 = unknown (Jmol's pink-grey).
constexpr std::array<std::uint32_t, 110> kJmol = {
    0xFF1493, 0xFFFFFF, 0xD9FFFF, 0xCC80FF, 0xC2FF00, 0xFFB5B5, 0x909090, 0x3050F8, 0xFF0D0D, 0x90E050,
    0xB3E3F5, 0xAB5CF2, 0x8AFF00, 0xBFA6A6, 0xF0C8A0, 0xFF8000, 0xFFFF30, 0x1FF01F, 0x80D1E3, 0x8F40D4,
    0x3DFF00, 0xE6E6E6, 0xBFC2C7, 0xA6A6AB, 0x8A99C7, 0x9C7AC7, 0xE06633, 0xF090A0, 0x50D050, 0xC88033,
    0x7D80B0, 0xC28F8F, 0x668F8F, 0xBD80E3, 0xFFA100, 0xA62929, 0x5CB8D1, 0x702EB0, 0x00FF00, 0x94FFFF,
    0x94E0E0, 0x73C2C9, 0x54B5B5, 0x3B9E9E, 0x248F8F, 0x0A7D8C, 0x006985, 0xC0C0C0, 0xFFD98F, 0xA67573,
    0x668080, 0x9E63B5, 0xD47A00, 0x940094, 0x429EB0, 0x57178F, 0x00C900, 0x70D4FF, 0xFFFFC7, 0xD9FFC7,
    0xC7FFC7, 0xA3FFC7, 0x8FFFC7, 0x61FFC7, 0x45FFC7, 0x30FFC7, 0x1FFFC7, 0x00FF9C, 0x00E675, 0x00D452,
    0x00BF38, 0x00AB24, 0x4DC2FF, 0x4DA6FF, 0x2194D6, 0x267DAB, 0x266696, 0x175487, 0xD0D0E0, 0xFFD123,
    0xB8B8D0, 0xA6544D, 0x575961, 0x9E4FB5, 0xAB5C00, 0x754F45, 0x428296, 0x420066, 0x007D00, 0x70ABFA,
    0x00BAFF, 0x00A1FF, 0x008FFF, 0x0080FF, 0x006BFF, 0x545CF2, 0x785CE3, 0x8A4FE3, 0xA136D4, 0xB31FD4,
    0xB31FBA, 0xB30DA6, 0xBD0D87, 0xC70066, 0xCC0059, 0xD1004F, 0xD90045, 0xE00038, 0xE6002E, 0xEB0026};

struct Radius { int z; float r; };
// Bondi 1964, extended by Mantina et al. 2009 for main-group elements Bondi left out.
constexpr Radius kBondi[] = {
    {1, 1.20f},  {2, 1.40f},  {3, 1.82f},  {4, 1.53f},  {5, 1.92f},  {6, 1.70f},  {7, 1.55f},
    {8, 1.52f},  {9, 1.47f},  {10, 1.54f}, {11, 2.27f}, {12, 1.73f}, {13, 1.84f}, {14, 2.10f},
    {15, 1.80f}, {16, 1.80f}, {17, 1.75f}, {18, 1.88f}, {19, 2.75f}, {20, 2.31f}, {28, 1.63f},
    {29, 1.40f}, {30, 1.39f}, {31, 1.87f}, {32, 2.11f}, {33, 1.85f}, {34, 1.90f}, {35, 1.85f},
    {36, 2.02f}, {37, 3.03f}, {38, 2.49f}, {46, 1.63f}, {47, 1.72f}, {48, 1.58f}, {49, 1.93f},
    {50, 2.17f}, {51, 2.06f}, {52, 2.06f}, {53, 1.98f}, {54, 2.16f}, {55, 3.43f}, {56, 2.68f},
    {78, 1.72f}, {79, 1.66f}, {80, 1.55f}, {81, 1.96f}, {82, 2.02f}, {83, 2.07f}, {84, 1.97f},
    {85, 2.02f}, {86, 2.20f}, {87, 3.48f}, {88, 2.83f}, {92, 1.86f}};
constexpr float kDefaultVdw = 1.80f;

// Cordero et al. 2008 covalent radii (sp3 carbon, low-spin Mn/Fe/Co), Å, Z = 1..96.
constexpr std::array<float, 97> kCovalent = {
    1.50f, 0.31f, 0.28f, 1.28f, 0.96f, 0.84f, 0.76f, 0.71f, 0.66f, 0.57f, 0.58f, 1.66f, 1.41f,
    1.21f, 1.11f, 1.07f, 1.05f, 1.02f, 1.06f, 2.03f, 1.76f, 1.70f, 1.60f, 1.53f, 1.39f, 1.39f,
    1.32f, 1.26f, 1.24f, 1.32f, 1.22f, 1.22f, 1.20f, 1.19f, 1.20f, 1.20f, 1.16f, 2.20f, 1.95f,
    1.90f, 1.75f, 1.64f, 1.54f, 1.47f, 1.46f, 1.42f, 1.39f, 1.45f, 1.44f, 1.42f, 1.39f, 1.39f,
    1.38f, 1.39f, 1.40f, 2.44f, 2.15f, 2.07f, 2.04f, 2.03f, 2.01f, 1.99f, 1.98f, 1.98f, 1.96f,
    1.94f, 1.92f, 1.92f, 1.89f, 1.90f, 1.87f, 1.87f, 1.75f, 1.70f, 1.62f, 1.51f, 1.44f, 1.41f,
    1.36f, 1.36f, 1.32f, 1.45f, 1.46f, 1.48f, 1.40f, 1.50f, 1.50f, 2.60f, 2.21f, 2.15f, 2.06f,
    2.00f, 1.96f, 1.90f, 1.87f, 1.80f, 1.69f};

// IUPAC standard atomic weights (abridged), u, Z = 1..94; 0 for 0 and beyond.
constexpr std::array<float, 95> kMass = {
    0.0f,     1.008f,   4.0026f,  6.94f,    9.0122f,  10.81f,   12.011f,  14.007f,  15.999f,
    18.998f,  20.180f,  22.990f,  24.305f,  26.982f,  28.085f,  30.974f,  32.06f,   35.45f,
    39.948f,  39.098f,  40.078f,  44.956f,  47.867f,  50.942f,  51.996f,  54.938f,  55.845f,
    58.933f,  58.693f,  63.546f,  65.38f,   69.723f,  72.630f,  74.922f,  78.971f,  79.904f,
    83.798f,  85.468f,  87.62f,   88.906f,  91.224f,  92.906f,  95.95f,   97.0f,    101.07f,
    102.91f,  106.42f,  107.87f,  112.41f,  114.82f,  118.71f,  121.76f,  127.60f,  126.90f,
    131.29f,  132.91f,  137.33f,  138.91f,  140.12f,  140.91f,  144.24f,  145.0f,   150.36f,
    151.96f,  157.25f,  158.93f,  162.50f,  164.93f,  167.26f,  168.93f,  173.05f,  174.97f,
    178.49f,  180.95f,  183.84f,  186.21f,  190.23f,  192.22f,  195.08f,  196.97f,  200.59f,
    204.38f,  207.2f,   208.98f,  209.0f,   210.0f,   222.0f,   223.0f,   226.0f,   227.0f,
    232.04f,  231.04f,  238.03f,  237.0f,   244.0f};

bool valid(int z) { return z > 0 && z <= max_atomic_number; }

}  // namespace

std::string_view element_symbol(int z) { return valid(z) ? kSymbols[z] : kSymbols[0]; }

int element_from_symbol(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  if (s.empty() || s.size() > 2) return 0;
  std::string norm(1, char(std::toupper(static_cast<unsigned char>(s[0]))));
  if (s.size() == 2) norm += char(std::tolower(static_cast<unsigned char>(s[1])));
  for (int z = 1; z <= max_atomic_number; ++z)
    if (norm == kSymbols[z]) return z;
  return 0;
}

int guess_element(std::string_view atom_name, std::string_view residue_name) {
  std::string n;
  for (char c : atom_name)
    if (std::isalpha(static_cast<unsigned char>(c))) n += char(std::toupper(static_cast<unsigned char>(c)));
  if (n.empty()) return 0;
  std::string res;
  for (char c : residue_name) res += char(std::toupper(static_cast<unsigned char>(c)));
  // A single-atom ion residue is usually named after its element (NA, CL, MG, ZN, CA, K, ...).
  if (n == res || res == n + "+" || res == n + "-") {
    if (int z = element_from_symbol(n)) return z;
  }
  static const char* kIonNames[][2] = {{"SOD", "Na"}, {"POT", "K"},  {"CLA", "Cl"}, {"CAL", "Ca"},
                                       {"CES", "Cs"}, {"LIT", "Li"}, {"ZN2", "Zn"}, {"MG2", "Mg"}};
  for (auto& p : kIonNames)
    if (res == p[0] && (n == res || n.size() <= 3)) return element_from_symbol(p[1]);
  // Otherwise the first letter is the element, except for the common two-letter ions/halogens in
  // residues named after them (handled above); "OW", "HW1", "MW" (virtual site) fall through.
  if (n.size() >= 2 && (n.rfind("CL", 0) == 0) && res != "CYS" && n.size() <= 3 && res.size() <= 3 &&
      res.find("CL") != std::string::npos)
    return 17;
  if (n[0] == 'M' || n[0] == 'L' || n[0] == 'E') return 0;  // virtual sites (MW, LP, EP)
  return element_from_symbol(n.substr(0, 1));
}

Rgba element_color(int z) {
  std::uint32_t c = (z > 0 && z < int(kJmol.size())) ? kJmol[z] : kJmol[0];
  return pack_rgba(std::uint8_t(c >> 16), std::uint8_t(c >> 8), std::uint8_t(c));
}

float vdw_radius(int z) {
  for (const auto& e : kBondi)
    if (e.z == z) return e.r;
  return kDefaultVdw;
}

float covalent_radius(int z) { return (z > 0 && z < int(kCovalent.size())) ? kCovalent[z] : 1.50f; }

float atomic_mass(int z) { return (z > 0 && z < int(kMass.size())) ? kMass[z] : 0.0f; }

}  // namespace tessera::mol
