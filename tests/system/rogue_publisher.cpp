// rogue_publisher: a DDS participant that tries to command a running sim (secure_system.sh).
//
// It joins with the DDS options it is given (with or without --security: no security, an
// insider's or an impostor's folder) once --info FILE appears (written by fake_sim
// --rogue-info: "RUN_ID NEXT_TICK ..."), creates an Actuators writer and publishes forged
// answers for the next ticks of that run for --for-ms. With --user-requests it publishes key
// requests (UserRequest, key "d", source "rogue NAME") instead, at once, with no --info. Whether
// any of them reached the sim is counted on the sim's side (fake_sim --expect-actuator-writers);
// this program only reports what it could do. A participant or writer that DDS Security refuses
// locally is reported and is not an error (exit code 0): that is one of the outcomes secure mode
// should give.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "dds_command_line.hpp"
#include "dds_convert.hpp"
#include "dds_node.hpp"
#include "vesvisionPubSubTypes.h"

namespace {

using ves::dds::Clock;
using ves::dds::Millis;

int usage(const char* why) {
  std::fprintf(stderr,
               "rogue_publisher: %s\n"
               "usage: rogue_publisher --name NAME (--info FILE | --user-requests) [--for-ms N] "
               "[DDS options]\n%s",
               why, ves::dds::dds_options_usage().c_str());
  return 2;
}

// --user-requests: key requests as a viewer sends them, for `for_ms`.
int publish_user_requests(const ves::dds::DdsConfig& config, const std::string& name, int for_ms) {
  using RequestWriter = ves::dds::Writer<ves::idl::UserRequest, ves::idl::UserRequestPubSubType>;
  std::unique_ptr<ves::dds::Participant> participant;
  std::unique_ptr<RequestWriter> writer;
  try {
    participant = std::make_unique<ves::dds::Participant>(config);
    writer = std::make_unique<RequestWriter>(*participant, ves::dds::kUserRequestsTopic,
                                             "ves_user_requests_writer");
  } catch (const std::exception& e) {
    std::printf("rogue %s: refused locally: %s\n", name.c_str(), e.what());
    return 0;
  }
  int written = 0, max_matched = 0;
  for (const auto end = Clock::now() + Millis(for_ms); Clock::now() < end;) {
    ves::UserRequestData request;
    request.key = "d";
    request.source = "rogue " + name;
    auto sample = ves::dds::to_idl(request);
    if (writer->write(sample)) ++written;
    max_matched = std::max(max_matched, writer->matched());
    std::this_thread::sleep_for(Millis(50));
  }
  std::printf("rogue %s: %d forged UserRequests written, at most %d sim readers matched\n",
              name.c_str(), written, max_matched);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  ves::dds::DdsConfig config;
  std::string name = "rogue", info_file;
  int for_ms = 3000;
  bool user_requests = false;
  try {
    for (std::size_t i = 0; i < args.size(); ++i) {
      if (ves::dds::take_dds_option(args, i, config)) continue;
      if (args[i] == "--help") {
        usage("a test program of secure mode (tests/system/secure_system.sh)");
        return 0;
      }
      if (args[i] == "--user-requests") {
        user_requests = true;
        continue;
      }
      if (i + 1 >= args.size()) return usage(("bad argument " + args[i]).c_str());
      if (args[i] == "--name")
        name = args[++i];
      else if (args[i] == "--info")
        info_file = args[++i];
      else if (args[i] == "--for-ms")
        for_ms = std::stoi(args[++i]);
      else
        return usage(("unknown option " + args[i]).c_str());
    }
  } catch (const std::exception& e) {
    return usage(e.what());
  }
  if (info_file.empty() && !user_requests) return usage("--info FILE is required");
  config.node_name = name;
  if (user_requests) return publish_user_requests(config, name, for_ms);

  // Wait for what an eavesdropper would know of the run; join only then, as a rogue joining a
  // running system does (rogues handshaking all along slow the real handshake on a loaded
  // machine, which is not what this test is about).
  unsigned long long run_id = 0, next_tick = 0;
  for (const auto deadline = Clock::now() + std::chrono::seconds(60);;) {
    std::ifstream in(info_file);
    if (in >> run_id >> next_tick) break;
    if (Clock::now() > deadline) {
      std::printf("rogue %s: no %s within 60 s\n", name.c_str(), info_file.c_str());
      return 1;
    }
    std::this_thread::sleep_for(Millis(20));
  }

  std::unique_ptr<ves::dds::Participant> participant;
  std::unique_ptr<ves::dds::Writer<ves::idl::Actuators, ves::idl::ActuatorsPubSubType>> writer;
  try {
    participant = std::make_unique<ves::dds::Participant>(config);
    writer = std::make_unique<ves::dds::Writer<ves::idl::Actuators, ves::idl::ActuatorsPubSubType>>(
        *participant, ves::dds::kActuatorsTopic, "ves_actuators_writer");
  } catch (const std::exception& e) {
    std::printf("rogue %s: refused locally: %s\n", name.c_str(), e.what());
    return 0;
  }

  int written = 0, max_matched = 0;
  for (const auto end = Clock::now() + Millis(for_ms); Clock::now() < end;) {
    // Answers for the next ticks: whichever the sim waits for, one of them is it.
    for (unsigned long long t = next_tick; t < next_tick + 20; ++t) {
      ves::ActuatorsData forged;
      forged.run_id = run_id;
      forged.tick = t;
      forged.gun_set = true;
      forged.gun_current_A = 1e3;
      forged.gun_voltage_V = 1e6;
      forged.commands.push_back(
          {ves::CommandKind::kWriteMessage, -1, 0, 0, 0, "forged by " + name});
      auto sample = ves::dds::to_idl(forged);
      if (writer->write(sample)) ++written;
    }
    max_matched = std::max(max_matched, writer->matched());
    std::this_thread::sleep_for(Millis(20));
  }
  std::printf("rogue %s: %d forged Actuators written, at most %d sim readers matched\n",
              name.c_str(), written, max_matched);
  return 0;
}
