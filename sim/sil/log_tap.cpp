#include "sil/log_tap.hpp"

#include <stdexcept>

namespace sepnav {

LogTap::LogTap(Bus& bus, const std::string& path) : bus_(bus)
{
    file_ = std::make_unique<lcm::LCM>("file://" + path + "?mode=w");
    if (!file_->good()) throw std::runtime_error("cannot open LCM log '" + path + "' for writing");
    sub_ = bus_.subscribe(".*", &LogTap::on_any, this, 100000);
}

LogTap::~LogTap()
{
    if (sub_) bus_.unsubscribe(sub_);
}

void LogTap::on_any(const lcm::ReceiveBuffer* rbuf, const std::string& channel)
{
    file_->publish(channel, rbuf->data, static_cast<unsigned int>(rbuf->data_size));
    ++messages_;
}

}  // namespace sepnav
