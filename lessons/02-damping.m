%% Lesson 2: adding a damper
% A viscous damper pushes against the velocity with force -b x'. With the
% spring and the mass of lesson 1, Newton's law becomes
%
%     m x'' + b x' + k x = 0.
%
% The course adds a damper of b = 4 N s/m to m = 10 kg, k = 160 N/m, with
% the same start x(0) = 0, x'(0) = 6 m/s.
m = 10;      % mass (kg)
b = 4;       % damping coefficient (N s/m)
k = 160;     % stiffness (N/m)

%% By hand
% Divide by m:  x'' + 0.4 x' + 16 x = 0  (b/m = 0.4 -- not 4!).
% Characteristic equation r^2 + 0.4 r + 16 = 0:
%     r = -0.2 +- i*sqrt(16 - 0.04) = -0.2 +- i*wd,   wd = sqrt(15.96) = sqrt(399)/5.
% The damping ratio zeta = b/(2 sqrt(k m)) = 4/80 = 0.05 < 1: underdamped.
% x = e^(-0.2 t) (C1 cos(wd t) + C2 sin(wd t)); x(0) = 0 gives C1 = 0 and
% x'(0) = wd C2 = 6 gives C2 = 6/wd, so
%
%     x(t) = (6/wd) e^(-t/5) sin(wd t),  6/wd = 30/sqrt(399) = 1.5019 m.
zeta = b/(2*sqrt(k*m));
wn = sqrt(k/m);
wd = wn*sqrt(1 - zeta^2);
fprintf('zeta = %.4f, wn = %g rad/s, wd = %.6f rad/s\n', zeta, wn, wd);
assert(abs(zeta - 0.05) < 1e-15, 'zeta = 4/80');
assert(abs(wd - sqrt(399)/5) < 1e-12, 'wd = sqrt(399)/5');

%% The same with dsolve, in prime notation
% dsolve also reads x' and x'' in strings.
xd = dsolve("10*x'' + 4*x' + 160*x = 0", "x(0) = 0", "x'(0) = 6")
syms t
tt = linspace(0, 20, 81);
hand = 6/wd*exp(-tt/5).*sin(wd*tt);
assert(max(abs(double(subs(xd, t, tt)) - hand)) < 1e-12, 'dsolve should match the hand solution');

% And an independent numerical check with ode45.
opts = odeset('RelTol', 1e-8, 'AbsTol', 1e-10);
[tn, yn] = ode45(@(t, y) [y(2); -(b*y(2) + k*y(1))/m], [0 20], [0; 6], opts);
assert(max(abs(yn(:,1) - 6/wd*exp(-tn/5).*sin(wd*tn))) < 1e-6, 'ode45 should match');

% The oscillation decays inside the envelope +-(6/wd) e^(-zeta wn t); each
% period Td = 2 pi/wd the amplitude shrinks by e^(-zeta wn Td), about 27%.
ratio = exp(-zeta*wn*2*pi/wd);
fprintf('amplitude ratio per period: %.4f\n', ratio);

xdf = matlabFunction(xd);
tp = 0:0.01:20;
env = 6/wd*exp(-zeta*wn*tp);
figure
plot(tp, xdf(tp), 'b-', 'LineWidth', 1.5)
hold on
plot(tp, env, 'k--', tp, -env, 'k--')
hold off
grid on
xlabel('Time t (s)')
ylabel('Displacement x (m)')
title('Damped free vibration, b = 4 N s/m (\zeta = 0.05)')
legend('x(t)', 'envelope \pm(6/\omega_d) e^{-\zeta\omega_n t}')

%% Energy: why a damper makes the motion decay
% E = m v^2/2 + k x^2/2. Along a solution, dE/dt = v (m x'' + k x) = -b v^2:
% a positive b can only take energy out. Check on the ode45 solution that
% E never increases (up to the integration error).
E = (m*yn(:,2).^2 + k*yn(:,1).^2)/2;
assert(abs(E(1) - 180) < 1e-9, 'initial energy m*6^2/2 = 180 J');
assert(all(diff(E) < 1e-6), 'with b > 0 the energy must not increase');
fprintf('energy: %.1f J at t = 0, %.2f J at t = 20 s\n', E(1), E(end));

%% What the course actually typed: D2x - 4Dx + 16x = 0
% The notes solve dsolve('D2x-4Dx+16*x=0', 'Dx(0)=6', 'x(0)=0', 't').
% Two things differ from the damped system above:
%  * the sign: -4 Dx is a *negative* damping coefficient, a "damper" that
%    pushes along the velocity and feeds energy in;
%  * the scale: after dividing by m = 10, b = 4 N s/m gives 0.4 Dx, not 4 Dx.
% As typed, r^2 - 4 r + 16 = 0 has roots r = 2 +- 2 sqrt(3) i: a positive
% real part, so the motion GROWS like e^(2t). By hand: x(0) = 0 gives
% C1 = 0, and x'(0) = 2 sqrt(3) C2 = 6 gives C2 = sqrt(3):
%
%     x(t) = sqrt(3) e^(2t) sin(2 sqrt(3) t).
%
% odelab accepts the course's 4Dx without the * (MATLAB needs 4*Dx).
xs = dsolve('D2x-4Dx+16*x=0', 'Dx(0)=6', 'x(0)=0', 't')
tt3 = linspace(0, 3, 31);
hand3 = sqrt(3)*exp(2*tt3).*sin(2*sqrt(3)*tt3);
assert(max(abs(double(subs(xs, t, tt3)) - hand3)./max(1, abs(hand3))) < 1e-12, ...
       'dsolve should give sqrt(3) e^(2t) sin(2 sqrt(3) t)');

% Multiplying the typed equation by m = 10 shows what it means physically:
% 10 x'' - 40 x' + 160 x = 0, i.e. b = -40 N s/m, and dE/dt = +40 v^2 >= 0.
[tg, yg] = ode45(@(t, y) [y(2); 4*y(2) - 16*y(1)], [0 3], [0; 6], opts);
Eg = (m*yg(:,2).^2 + k*yg(:,1).^2)/2;
assert(all(diff(Eg) > -1e-6), 'with negative damping the energy must not decrease');
assert(abs(yg(end,1) - sqrt(3)*exp(6)*sin(6*sqrt(3))) < 1e-4*exp(6), 'ode45 vs the growing solution');
fprintf('negative damping: energy %.0f J at t = 0, %.3g J at t = 3 s\n', Eg(1), Eg(end));

%% Why 3/2 sin(4t) - 1/4 cos(4t) + 1/4 is not a solution
% The notes print x = 3/2 sin(4t) - 1/4 cos(4t) + 1/4 as dsolve's answer.
% It does satisfy both initial conditions (x(0) = 0 - 1/4 + 1/4 = 0 and
% x'(0) = 6 cos 0 + sin 0 = 6), which makes it look plausible, but
% substituting it into the equation fails. By hand:
%     x''  = -24 sin(4t) + 4 cos(4t)
%    -4 x' = -24 cos(4t) - 4 sin(4t)
%     16 x =  24 sin(4t) - 4 cos(4t) + 4
% so x'' - 4x' + 16x = -4 sin(4t) - 24 cos(4t) + 4, not 0. The warning
% signs were visible: it oscillates at 4 rad/s, the UNDAMPED frequency,
% never decays or grows, and the constant 1/4 could only come from a
% constant force on the right-hand side.
wrong = 3/2*sin(4*t) - 1/4*cos(4*t) + 1/4;
r_typed = simplify(diff(wrong, t, 2) - 4*diff(wrong, t) + 16*wrong)
assert(isAlways(r_typed == -4*sin(4*t) - 24*cos(4*t) + 4), 'hand residual for the typed ODE');
% Nor does it solve the damped equation it was meant for: 10x'' + 4x' + 160x
% = 4 sin(4t) + 24 cos(4t) + 40 (the x'' + 16x part leaves 4, times 10).
r_meant = simplify(10*diff(wrong, t, 2) + 4*diff(wrong, t) + 160*wrong)
assert(isAlways(r_meant == 4*sin(4*t) + 24*cos(4*t) + 40), 'hand residual for the damped ODE');

% The grade builtin does the same checks a teacher would, with feedback.
g = grade('3/2*sin(4*t) - 1/4*cos(4*t) + 1/4', 'type', 'solution', ...
          'ode', 'D2x - 4*Dx + 16*x = 0', 'conditions', {'x(0) = 0', 'Dx(0) = 6'});
fprintf('\ngrade of the course''s answer: score %g\n  %s\n', g.score, g.feedback);
assert(~g.correct, 'the course answer must be graded wrong');
assert(g.checks.ode == 0, 'the ODE check must be the one that fails');
g2 = grade('sqrt(3)*exp(2*t)*sin(2*sqrt(3)*t)', 'type', 'solution', ...
           'ode', 'D2x - 4*Dx + 16*x = 0', 'conditions', {'x(0) = 0', 'Dx(0) = 6'});
assert(g2.correct, 'the hand solution must be graded right');

figure
tp3 = 0:0.01:3;
plot(tp3, sqrt(3)*exp(2*tp3).*sin(2*sqrt(3)*tp3), 'r-', 'LineWidth', 1.5)
hold on
plot(tp3, 1.5*sin(4*tp3) - 0.25*cos(4*tp3) + 0.25, 'k--', 'LineWidth', 1.5)
hold off
grid on
xlabel('Time t (s)')
ylabel('Displacement x (m)')
title('x'''' - 4x'' + 16x = 0: the true solution grows')
legend('\surd3 e^{2t} sin(2\surd3 t) (correct)', '3/2 sin 4t - 1/4 cos 4t + 1/4 (course)')

%% Key results
fprintf('\nb = 4 N s/m:      x = %s  (zeta = %.2f)\n', char(xd), zeta);
fprintf('as typed (-4Dx):  x = %s  (grows)\n', char(xs));
fprintf('course answer residual in the typed ODE: %s\n', char(r_typed));
