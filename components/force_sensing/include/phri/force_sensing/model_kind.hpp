// Which compensation model a calibration (or a scenario's contact section) uses; read and written by
// name in config files.
#pragma once

#include "phri/core/config.hpp"

#include <array>

namespace phri::force {

enum class ModelKind { None, Polynomial, MassCom };

constexpr auto enumNames(ModelKind) {
  return std::array{config::EnumName<ModelKind>{"polynomial", ModelKind::Polynomial},
                    config::EnumName<ModelKind>{"mass_com", ModelKind::MassCom},
                    config::EnumName<ModelKind>{"none", ModelKind::None}};
}

}  // namespace phri::force
