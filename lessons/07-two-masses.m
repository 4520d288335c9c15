%% Lesson 7: two masses, three springs -- eigenmodes
% Wall -- k1 -- m1 -- k2 -- m2 -- k3 -- wall. With x1, x2 the displacements
% of the masses from equilibrium, spring k2 is stretched by x2 - x1, so
%
%     m1 x1'' = -k1 x1 + k2 (x2 - x1)
%     m2 x2'' = -k2 (x2 - x1) - k3 x2
%
% or, in matrix form, M x'' + K x = 0 with
%
%     M = [m1 0; 0 m2],   K = [k1+k2  -k2; -k2  k2+k3].
%
% K is symmetric: the force spring k2 puts on m1 per unit x2 equals the
% force it puts on m2 per unit x1 (lesson 9 shows what goes wrong otherwise).
% The course's GUI uses m1 = m2 = 1 kg and k1 = k2 = k3 = 1 N/m.
m1 = 1; m2 = 1; k1 = 1; k2 = 1; k3 = 1;
M = [m1 0; 0 m2];
K = [k1+k2, -k2; -k2, k2+k3];

%% Natural frequencies and mode shapes
% Try x = v cos(w t): (K - w^2 M) v = 0 has a nonzero v only where
% det(K - w^2 M) = 0. By hand: (2 - w^2)^2 - 1 = 0, so w^2 = 1 or 3:
%     w1 = 1 rad/s,        v1 = [1; 1]   (the masses move together)
%     w2 = sqrt(3) rad/s,  v2 = [1; -1]  (they move against each other)
% In mode 1 the middle spring is never stretched, so each mass feels only
% its outer spring: w1^2 = k1/m1 = 1. In mode 2 the middle point of k2
% stays still, so each mass sees k1 plus a half-length k2 (stiffness 2 k2):
% w2^2 = (k1 + 2 k2)/m1 = 3.
[V, D] = eig(K, M)
w = sqrt(diag(D));
fprintf('natural frequencies: %.4f rad/s, %.4f rad/s (%.4f Hz, %.4f Hz)\n', w, w/(2*pi));
assert(max(abs(w - [1; sqrt(3)])) < 1e-12, 'w = 1 and sqrt(3)');
% eig(K, M) scales the modes so that V'*M*V = I: each is [1; +-1]/sqrt(2).
assert(norm(V'*M*V - eye(2)) < 1e-12, 'mass-normalised modes');
assert(abs(abs(V(1,1)) - 1/sqrt(2)) < 1e-12 && V(1,1)*V(2,1) > 0 && V(1,2)*V(2,2) < 0, 'mode shapes');
% The exact eigenvalues, symbolically:
lam = eig(sym(K))

% The course's GUI instead takes A = M\(-K), written out as
% [[-(k1+k2), k2]/m1; [k2, -(k2+k3)]/m2], whose eigenvalues are -w^2. Its
% ascending sort puts -3 first, i.e. "from higher frequency to lower" as
% its comment says -- so its "first eigenmode" button starts the FAST mode.
A = [[-(k1+k2), k2]/m1; [k2, -(k2+k3)]/m2];
[evec, evals] = eig(A);
[~, ix] = sort(diag(evals));
evec = evec(:, ix);
assert(max(abs(sort(-diag(evals)) - [1; 3])) < 1e-12, 'eig(A) gives -w^2');

%% Free response started in a mode: the shape is kept
% Released from x(0) = v_i at rest, the motion is x(t) = v_i cos(w_i t):
% both masses oscillate at one frequency with a fixed ratio. Integrate
% the course's right-hand side (the local function masses below) and compare.
opts = odeset('RelTol', 1e-9, 'AbsTol', 1e-12);
tspan = 0:0.02:20;
figure
for i = 1:2
  x0 = V(:, i);
  [tn, y] = ode45(@(t, y) masses(t, y, m1, m2, k1, k2, k3), tspan, [x0(1); 0; x0(2); 0], opts);
  exact = x0*cos(w(i)*tn');
  assert(max(max(abs([y(:,1)'; y(:,3)'] - exact))) < 1e-6, sprintf('mode %d response', i));
  subplot(3, 1, i)
  plot(tn, y(:,1), 'b-', tn, y(:,3), 'r--', 'LineWidth', 1.5)
  grid on
  xlabel('Time t (s)')
  ylabel('Displacement (m)')
  title(sprintf('Started in mode %d: \\omega_%d = %.4f rad/s', i, i, w(i)))
  legend('x_1', 'x_2')
end

%% Free response from a mix: x1(0) = 1 m, x2(0) = 0, at rest
% Any start is a combination of the modes: [1; 0] = (v1 + v2)/2 with
% v1 = [1; 1], v2 = [1; -1], so
%     x1(t) = (cos t + cos(sqrt(3) t))/2,   x2(t) = (cos t - cos(sqrt(3) t))/2.
% Energy passes back and forth between the masses. dsolve finds the same
% answer for the coupled system directly.
syms x1(t) x2(t)
Dx1 = diff(x1, t); Dx2 = diff(x2, t);
S = dsolve([m1*diff(x1, t, 2) == -(k1+k2)*x1 + k2*x2, m2*diff(x2, t, 2) == k2*x1 - (k2+k3)*x2], ...
           [x1(0) == 1, x2(0) == 0, Dx1(0) == 0, Dx2(0) == 0])
assert(isAlways(simplify(S.x1 - (cos(t) + cos(sqrt(3)*t))/2) == 0), 'x1 by modal superposition');
assert(isAlways(simplify(S.x2 - (cos(t) - cos(sqrt(3)*t))/2) == 0), 'x2 by modal superposition');
% The modal coordinates of the start: q(0) = V'*M*x(0) (since V'*M*V = I).
q0 = V'*M*[1; 0];
[tn, y] = ode45(@(t, y) masses(t, y, m1, m2, k1, k2, k3), tspan, [1; 0; 0; 0], opts);
xsup = V*(q0.*cos(w*tn'));
assert(max(max(abs([y(:,1)'; y(:,3)'] - xsup))) < 1e-6, 'ode45 vs modal superposition');
subplot(3, 1, 3)
plot(tn, y(:,1), 'b-', tn, y(:,3), 'r--', 'LineWidth', 1.5)
grid on
xlabel('Time t (s)')
ylabel('Displacement (m)')
title('Started at x_1 = 1, x_2 = 0: both modes')
legend('x_1', 'x_2')

%% Unequal masses: m2 = 2 kg
% det(K - w^2 M) = (2 - w^2)(2 - 2 w^2) - 1 = 2 w^4 - 6 w^2 + 3 = 0, so
% w^2 = (3 -+ sqrt(3))/2 = 0.6340, 2.3660. The modes are no longer
% symmetric: in the slow one the heavy mass moves more.
M2 = [1 0; 0 2];
[V2, D2] = eig(K, M2);
w2 = sqrt(diag(D2));
assert(max(abs(diag(D2) - [(3 - sqrt(3))/2; (3 + sqrt(3))/2])) < 1e-12, 'unequal masses');
assert(abs(V2(2,1)/V2(1,1)) > 1, 'in the slow mode the heavier mass moves more');
fprintf('m2 = 2 kg: w = %.4f, %.4f rad/s; slow mode x2/x1 = %.4f, fast mode x2/x1 = %.4f\n', ...
        w2, V2(2,1)/V2(1,1), V2(2,2)/V2(1,2));
% Each ratio follows from the first row of (K - w^2 M) v = 0: x2/x1 = 2 - w^2.
assert(max(abs([V2(2,1)/V2(1,1); V2(2,2)/V2(1,2)] - (2 - w2.^2))) < 1e-12, 'mode ratios');

%% Key results
fprintf('\nm1 = m2 = 1 kg: w = %.4f and %.4f rad/s, modes [1 1] and [1 -1]\n', w);
fprintf('x1(t) = %s,  x2(t) = %s\n', char(S.x1), char(S.x2));

function dy = masses(~, y, m1, m2, k1, k2, k3)
  % The course's right-hand side: y = [x1; v1; x2; v2].
  dy = zeros(4, 1);
  dy(1) = y(2);
  dy(2) = (-(k1+k2)*y(1) + k2*y(3))/m1;
  dy(3) = y(4);
  dy(4) = (k2*y(1) - (k2+k3)*y(3))/m2;
end
