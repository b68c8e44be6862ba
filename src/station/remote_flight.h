#pragma once
// Flying a MAVLink vehicle over UDP (issue 13 items 1-3): reckon-uav, or any
// MAVLink v2 vehicle that sends ATTITUDE (and the angle of attack as
// NAMED_VALUE_FLOAT "AOA") and takes MANUAL_CONTROL.
//
// Per pass, in real time on one thread:
//  stick (120 Hz)   the person's stick or the pilot model on the error
//                   shown -> MANUAL_CONTROL to the vehicle;
//  arrivals         each telemetry sample is time-stamped by the vehicle
//                   (time_boot_ms), mapped to the station's clock by the
//                   TIMESYNC clock offset (link::ClockSync), its downlink
//                   latency measured (arrival - stamp), and held for the
//                   added delay (N display frames, as the thesis buffered
//                   33.3 ms video frames) before the estimator sees it;
//  estimator        updated once per released sample, at that sample's own
//                   time stamp: the compensator is discretised at the
//                   vehicle's telemetry period and stepped per sample (a
//                   missing sample is a stale step: the predictor holds its
//                   state), with the prediction horizon
//                   link::HorizonTracker gives from the measured latency
//                   plus the buffered delay, so a changing link delay is
//                   followed as it changes;
//  display (30 Hz)  the newest estimate's prediction; link::LinkMonitor
//                   (through TelemetryReceiver) declares the link lost
//                   after 0.3 s without a sample: the HUD freezes and says
//                   LINK LOST, and recovers when samples return.
// RMSTE (eq. F.1) compares theta_T with the vehicle's telemetered pitch
// shifted by the delay the display does not compensate: the uplink (taken
// as half the TIMESYNC round trip) and the part of the shown data's age
// beyond the predictor's horizon.
#include "station/station_run.h"

namespace reckon::station {

StationSummary run_remote(const StationOptions& o);

}  // namespace reckon::station
