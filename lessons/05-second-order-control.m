%% Lesson 5: the figures of a second-order system, and P, I, D control
% Write the spring-mass-damper m x'' + B x' + k x = f(t) as a transfer
% function from force to displacement (Laplace transform, zero initial
% conditions):
%
%     X(s)/F(s) = 1/(m s^2 + B s + k) = (1/k) wn^2/(s^2 + 2 zeta wn s + wn^2),
%
% with natural frequency wn = sqrt(k/m) and damping ratio zeta = B/(2 sqrt(k m)).
% Everything about the step and frequency responses follows from zeta and wn.

%% The course's figures, undamped first (B = 0)
% The course runs its script with B = 0. Then zeta = 0: the poles sit on
% the imaginary axis at +-4i, the response never settles (T98 = Inf) and
% the resonance peak is infinite (MagPeak = Inf). Those Infs are right.
Mass = 10;      % kg
k = 160;        % N/m
B = 0;          % N s/m
zeta = B/(2*sqrt(k*Mass));
omegan = sqrt(k/Mass);
T98 = 4/(zeta*omegan);
MagPeak = (1/k)/(2*zeta*sqrt(1 - zeta^2));
sys0 = tf((omegan^2)/k, [1 2*zeta*omegan omegan^2])
p0 = pole(sys0);
assert(all(abs(real(p0)) < 1e-12) && abs(max(imag(p0)) - 4) < 1e-12, 'undamped poles at +-4i');
assert(isinf(T98) && isinf(MagPeak), 'no settling, infinite peak without damping');

%% The same figures with damping: B = 16 N s/m, so zeta = 16/80 = 0.2
% Formulas (for 0 < zeta < 1), with K = 1/k the static gain:
%   omegad = wn sqrt(1 - zeta^2)          damped natural frequency
%   Td = 2 pi/omegad, Tp = Td/2           damped period, time of the first peak
%   ymax = K (1 + exp(-zeta wn Tp))       first peak of the step response
%   T98 = 4/(zeta wn)                     settling estimate: e^(-4) = 1.8% < 2%
%   OmegaPeak = wn sqrt(1 - 2 zeta^2)     frequency of the resonance peak
%   MagPeak = K/(2 zeta sqrt(1 - zeta^2)) height of the resonance peak
% PhaseB1 = wn (1/5)^zeta and PhaseB2 = wn 5^zeta bracket the band where
% the phase swings from 0 to -180 degrees (the course's names are kept).
B = 16;
zeta = B/(2*sqrt(k*Mass));
K = 1/k;
sys = tf((omegan^2)/k, [1 2*zeta*omegan omegan^2])
omegad = omegan*sqrt(1 - zeta^2);
Td = 2*pi/omegad;
Tp = Td/2;
ymax = K*(1 + exp(-zeta*omegan*Tp));
T98 = 4/(zeta*omegan);
OmegaPeak = omegan*sqrt(1 - 2*zeta^2);
MagPeak = K/(2*zeta*sqrt(1 - zeta^2));
dBpeak = 20*log10(MagPeak);
PhaseB1 = omegan*(1/5)^zeta;
PhaseB2 = omegan*5^zeta;
fprintf('zeta = %.2f  wn = %g rad/s  wd = %.4f rad/s  Td = %.4f s  Tp = %.4f s\n', ...
        zeta, omegan, omegad, Td, Tp);
fprintf('ymax = %.6f m/N  T98 = %g s  OmegaPeak = %.4f rad/s  MagPeak = %.6f (%.2f dB)\n', ...
        ymax, T98, OmegaPeak, MagPeak, dBpeak);
fprintf('phase band %.3f .. %.3f rad/s\n', PhaseB1, PhaseB2);

%% Check the formulas against the system itself
% Poles: -zeta wn +- i omegad = -0.8 +- 3.9192i.
p = pole(sys);
assert(max(abs(sort(imag(p)) - [-omegad; omegad])) < 1e-12 && all(abs(real(p) + 0.8) < 1e-12), 'poles');
% stepinfo measures the step response. Its peak and peak time must be the
% formulas' ymax and Tp; the overshoot is exp(-zeta pi/sqrt(1 - zeta^2)) = 52.66%.
S = stepinfo(sys)
assert(abs(S.PeakTime - Tp) < 1e-6, 'peak time = Td/2');
assert(abs(S.Peak - ymax) < 1e-9, 'peak = K (1 + exp(-zeta wn Tp))');
assert(abs(S.Overshoot - 100*exp(-zeta*pi/sqrt(1 - zeta^2))) < 1e-6, 'overshoot formula');
% The true 2% settling time (SciPy's step response, searched on a 1e-5 s
% grid: 4.9005 s) is a little below the estimate 4/(zeta wn) = 5 s.
assert(abs(S.SettlingTime - 4.9005) < 1e-3, 'settling time');
% bode: the magnitude at OmegaPeak is MagPeak, and no frequency does better.
[magPk, ~] = bode(sys, OmegaPeak);
[mags, ~] = bode(sys, linspace(0.1, 10, 2001));
assert(abs(magPk - MagPeak) < 1e-12 && max(mags(:)) <= MagPeak + 1e-12, 'resonance peak');

PoleLoc = pole(sys);
figure
% (The course writes xx = zeros(length(PoleLoc)), a 2-by-2 matrix; plotting
% the poles needs their real and imaginary parts.)
plot(real(PoleLoc), imag(PoleLoc), 'rx', 'MarkerSize', 10, 'LineWidth', 2)
grid on
axis([-2 0.5 -5 5])
title('Pole location, \zeta = 0.2')
xlabel('Real axis (1/s)')
ylabel('Imaginary axis (rad/s)')
figure
step(sys)
grid on
title('Step response of 0.1/(s^2 + 1.6s + 16)')
figure
bode(sys)
grid on

%% Open loop and P, I, D control (after the CTMS example the course uses)
% m = 10 kg, c = 20 N s/m, k = 160 N/m. (The course's comments "% 1 kg",
% "% 12 N-s/m", "% 20 N/m" are left over from the example it copied, and
% all three loops are commented "P-only controller".) The closed loop with
% controller C(s) and unity feedback is T = C P/(1 + C P).
m = 10; c = 20; k = 160;
s = tf('s');
P = 1/(m*s^2 + c*s + k)
Kp = 200; Kd = 10; Ki = 70;
C1 = pid(Kp, 0, 0);
T1 = feedback(C1*P, 1)
C2 = pid(0, Ki, 0);
T2 = feedback(C2*P, 1)
C3 = pid(0, 0, Kd);
T3 = feedback(C3*P, 1)

%% What each loop does, by hand
% Open loop: DC gain 1/160 -- a unit force moves the mass 6.25 mm;
%   zeta = 20/(2 sqrt(1600)) = 0.25.
% P:  T1 = 200/(10 s^2 + 20 s + 360): DC gain 200/360 = 5/9, a steady-state
%     error of 4/9; wn = 6, zeta = 1/6, overshoot exp(-pi/sqrt(35)) = 58.8%,
%     peak time pi/sqrt(35) = 0.5310 s.
% I:  T2 = 70/(10 s^3 + 20 s^2 + 160 s + 70): DC gain 70/70 = 1 -- integral
%     action removes the steady-state error. Stable by Routh: 20*160 > 10*70.
% D:  T3 = 10 s/(10 s^2 + 30 s + 160): DC gain 0. Derivative action only
%     adds damping (c = 20 + 10 = 30); the step response is the impulse
%     response of 1/(s^2 + 3 s + 16):  y = e^(-1.5 t) sin(wd t)/wd,
%     wd = sqrt(16 - 2.25) = 3.7081, so the mass returns to 0.
assert(abs(dcgain(P) - 1/160) < 1e-15 && abs(dcgain(T1) - 5/9) < 1e-12, 'DC gains P, T1');
assert(abs(dcgain(T2) - 1) < 1e-12 && abs(dcgain(T3)) < 1e-15, 'DC gains T2, T3');
S1 = stepinfo(T1);
assert(abs(S1.Overshoot - 100*exp(-pi/sqrt(35))) < 1e-6 && abs(S1.PeakTime - pi/sqrt(35)) < 1e-6, 'P loop overshoot');
p2 = pole(T2);
assert(max(abs(sort(p2) - sort(roots([10 20 160 70])))) < 1e-9 && all(real(p2) < 0), 'I loop poles');
S2 = stepinfo(T2);
% SciPy's step response: no overshoot, 2% settling at 8.6362 s.
assert(S2.Overshoot < 1e-6 && abs(S2.SettlingTime - 8.6362) < 1e-3, 'I loop settling');
tt = 0:0.01:5;
wd3 = sqrt(16 - 2.25);
[y3, ~] = step(T3, tt);
assert(max(abs(y3(:)' - exp(-1.5*tt).*sin(wd3*tt)/wd3)) < 1e-12, 'D loop step response');
SP = stepinfo(P);
% SciPy: overshoot 44.434%, settling 3.5292 s (hand: exp(-0.25 pi/sqrt(0.9375)) = 44.43%).
assert(abs(SP.Overshoot - 100*exp(-0.25*pi/sqrt(1 - 0.25^2))) < 1e-6 && abs(SP.SettlingTime - 3.5292) < 1e-3, 'open loop');

figure
step(P)
hold on
step(T1, tt)
step(T2, tt)
step(T3, tt)
hold off
grid on
title('Step responses: open loop and P, I, D control')
legend('open loop', 'P (K_p = 200)', 'I (K_i = 70)', 'D (K_d = 10)')

%% Key results
fprintf('\n  system      DC gain   overshoot (%%)   settling 2%% (s)\n');
fprintf('  open loop  %8.5f   %13.2f   %15.3f\n', dcgain(P), SP.Overshoot, SP.SettlingTime);
fprintf('  P          %8.5f   %13.2f   %15.3f\n', dcgain(T1), S1.Overshoot, S1.SettlingTime);
fprintf('  I          %8.5f   %13.2f   %15.3f\n', dcgain(T2), S2.Overshoot, S2.SettlingTime);
fprintf('  D          %8.5f   %13s   %15s\n', dcgain(T3), '-', '-');
