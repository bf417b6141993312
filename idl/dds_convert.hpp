// Conversion between the plain structs (messages.hpp) and the fastddsgen types.
// Actuators and HardwareLimits throw std::invalid_argument (naming the field) for a flight state
// blob over kMaxFlightStateBytes (16 MiB), in either direction; nothing else throws.
#pragma once

#include "messages.hpp"
#include "vesvision.h"

namespace ves::dds {

idl::Sensors to_idl(const SensorsData& in);
SensorsData from_idl(const idl::Sensors& in);
idl::Actuators to_idl(const ActuatorsData& in);
ActuatorsData from_idl(const idl::Actuators& in);
idl::HardwareLimits to_idl(const HardwareLimitsData& in);
HardwareLimitsData from_idl(const idl::HardwareLimits& in);
idl::Scene to_idl(const SceneData& in);
SceneData from_idl(const idl::Scene& in);
idl::UserRequest to_idl(const UserRequestData& in);
UserRequestData from_idl(const idl::UserRequest& in);
idl::Event to_idl(const EventData& in);
EventData from_idl(const idl::Event& in);
idl::Status to_idl(const StatusData& in);
StatusData from_idl(const idl::Status& in);

}  // namespace ves::dds
