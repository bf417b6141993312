// DDS command-line options (dds_command_line.hpp).
#include "dds_command_line.hpp"

#include <charconv>
#include <stdexcept>
#include <system_error>

namespace ves::dds {

namespace {

enum class DdsOption { kDomainId, kPartition, kProfile, kQosFile, kSecurity };

[[noreturn]] void bad_value(const std::string& option, const std::string& value,
                            const std::string& why) {
  throw std::invalid_argument(option + ": '" + value + "' " + why);
}

// The option `arg` names ("--domain_id" or an alias), if any.
bool which_option(const std::string& arg, DdsOption& out) {
  if (arg.compare(0, 2, "--") != 0) return false;
  const std::string spelling = arg.substr(2);
  const auto& spellings = dds_option_spellings();
  for (std::size_t k = 0; k < spellings.size(); ++k) {
    if (spelling == spellings[k].name || (*spellings[k].alias && spelling == spellings[k].alias)) {
      out = static_cast<DdsOption>(k);
      return true;
    }
  }
  return false;
}

}  // namespace

const std::vector<DdsOptionSpelling>& dds_option_spellings() {
  // Same order as DdsOption.
  static const std::vector<DdsOptionSpelling> spellings = {
      {"domain_id", "domain"},  {"partition", ""}, {"dds_profile", "profile"},
      {"qos_file", "qos-file"}, {"security", ""},
  };
  return spellings;
}

bool take_dds_option(const std::vector<std::string>& args, std::size_t& i, DdsConfig& config) {
  DdsOption option{};
  if (i >= args.size() || !which_option(args[i], option)) return false;
  const std::string& typed = args[i];
  if (i + 1 >= args.size()) throw std::invalid_argument(typed + " needs a value (see --help)");
  const std::string& value = args[++i];
  switch (option) {
    case DdsOption::kDomainId: {
      int id = -1;
      const char* end = value.data() + value.size();
      const auto result = std::from_chars(value.data(), end, id);
      if (value.empty() || result.ec != std::errc() || result.ptr != end || id < 0 ||
          id > kMaxDomainId) {
        bad_value(typed, value, "is not an integer in 0.." + std::to_string(kMaxDomainId));
      }
      config.domain_id = id;
      break;
    }
    case DdsOption::kPartition:
      if (value.empty()) bad_value(typed, value, "must not be empty");
      config.partition = value;
      break;
    case DdsOption::kProfile:
      if (value.empty()) bad_value(typed, value, "must not be empty");
      config.profile = value;
      break;
    case DdsOption::kQosFile:
      config.qos_file = value;
      break;
    case DdsOption::kSecurity:
      config.security_dir = value;
      break;
  }
  return true;
}

std::string dds_options_usage() {
  const DdsConfig defaults;
  return "  --domain_id N          DDS domain id 0.." + std::to_string(kMaxDomainId) + " [" +
         std::to_string(defaults.domain_id) +
         "] (also --domain)\n"
         "  --partition NAME       DDS partition shared by the nodes of one run [" +
         defaults.partition +
         "]\n"
         "  --dds_profile NAME     participant profile: ves_local (shared memory + loopback),\n"
         "                         ves_shm, ves_udp (other hosts) [" +
         defaults.profile +
         "] (also --profile)\n"
         "  --qos_file FILE        QoS XML file (default: the built-in idl/vesvision_qos.xml)\n"
         "                         (also --qos-file)\n"
         "  --security DIR         secure mode (DDS Security): this role's folder made by\n"
         "                         scripts/ves-pki (docs/security.md); empty: none\n";
}

}  // namespace ves::dds
