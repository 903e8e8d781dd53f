// Motor mapping: pre-motor signals -> normalized servo commands inside each joint's
// walking window, shifted by the searching reflex; plus the servo convention
// (command <-> joint angle) shared with the Simbody model and the real robot.
#pragma once

namespace amos::control {

// Servo convention of the original (Mapping::getDegrees): deg = 70*cmd (TC front/hind),
// 60*cmd (TC middle), 75*cmd (CTr), 55*cmd - 75 (FTi), 45*cmd (BJ). motor in 0..18.
double commandToDegrees(int motor, double cmd);
double degreesToCommand(int motor, double deg);  // exact inverse

// Walking window. pre is the delayed/post-processed motor-neuron signal, search is the
// searching-reflex offset (accumulated foot error; halved for front legs by the caller).
// TC: [-0.91, 0.91] -> front 0..50 deg, middle -30..20, hind -60..-10 (in command units
// 0.0143/deg resp. 0.0167/deg). CTr: [-1, 0.96] -> 45..75 deg minus the offset
// (offset deg = search*115/110, hind legs search*115/150). FTi: [-1, 1] -> -130..-120 deg
// plus the offset (offset deg = search), expressed as 0.0182*deg + 1.3636.
double walkingWindow(int motor, double pre, double search);

// Elevator reflex amplitudes: TC is shifted back by 0.8; CTr set to 1.0; FTi set to 0.7.
double elevatorAmplitude(int motor);

}  // namespace amos::control
