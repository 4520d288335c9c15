%% Lesson 8: a cart with a pendulum -- nonlinear, two degrees of freedom
% A cart of mass M rolls on a horizontal track, tied to a wall by a spring
% k and slowed by a damper C. A pendulum of length l with a point mass m
% hangs from the cart. Coordinates: the cart position x(t) and the
% pendulum angle th(t) from the vertical. The course's numbers:
% M = 10 kg, m = 2 kg, k = 40 N/m, C = 2 N s/m, g = 9.81 m/s^2, l = 0.5 m.
% (The course's code declares the length as I = 0.5 -- capital i -- but
% writes l in some of its formulas, where l is undefined.)
Mc = 10; mp = 2; kc = 40; Cc = 2; gc = 9.81; lc = 0.5;

%% Equations of motion by Lagrange's method
% The bob is at (x + l sin th, -l cos th), so
%     T = M x'^2/2 + m ((x' + l th' cos th)^2 + (l th' sin th)^2)/2
%     V = k x^2/2 + m g l (1 - cos th)
%     D = C x'^2/2   (Rayleigh's dissipation function; the course writes
%                     C x'/2, which is not quadratic and gives no damper force)
syms x(t) th(t)
syms M m k C g l positive
xd = diff(x, t); thd = diff(th, t);
T = M*xd^2/2 + m*((xd + l*thd*cos(th))^2 + (l*thd*sin(th))^2)/2;
V = k*x^2/2 + m*g*l*(1 - cos(th));
D = C*xd^2/2;
eqs = lagrange(T, V, D, [x, th], t)
% Newton's method (the course's equations (7) and (8), which are right):
%   (M + m) x'' + m l th'' cos th - m l th'^2 sin th + k x + C x' = 0
%   m x'' cos th + m l th'' + m g sin th = 0
% Lagrange's theta equation is l times the second: it is a moment balance.
newton1 = (M + m)*diff(x, t, 2) + m*l*diff(th, t, 2)*cos(th) - m*l*thd^2*sin(th) + k*x + C*xd;
newton2 = m*diff(x, t, 2)*cos(th) + m*l*diff(th, t, 2) + m*g*sin(th);
assert(isAlways(simplify(lhs(eqs(1)) - newton1) == 0), 'x equation');
assert(isAlways(simplify(lhs(eqs(2)) - l*newton2) == 0), 'theta equation = l * Newton');

%% Linearise about the hanging equilibrium and read off M, C, K
% sin th ~ th, cos th ~ 1, and products of small quantities (th'^2 th)
% are dropped. The course keeps a term -m l th' in its "C matrix"; it is
% what is left of m l th'^2 sin th, which is of third order and must go.
lin = linearize(eqs, [x, th], [0, 0]);
[Ms, Cs, Ks] = mck(lin, [x, th])
% By hand: M = [M+m  m l;  m l  m l^2],  C = [C 0; 0 0],  K = [k 0; 0 m g l].
assert(all(all(isAlways(Ms == [M + m, m*l; m*l, m*l^2]))), 'mass matrix');
assert(all(all(isAlways(Ks == [k, 0; 0, m*g*l]))), 'stiffness matrix');
pars = [M m k C g l];
vals = [Mc mp kc Cc gc lc];
Mn = double(subs(Ms, pars, vals));
Cn = double(subs(Cs, pars, vals));
Kn = double(subs(Ks, pars, vals));

%% Natural frequencies and mode shapes
% det(K - w^2 M) = 0:  ((M+m) w^2 - k)(m l w^2 - m g) ... expanded,
%     l M w^4 - (k l + g (m + M)) w^2 + g k = 0,
%     w^2 = (k l + g (m+M) -+ sqrt((k l + g (m+M))^2 - 4 g k l M))/(2 l M)
% -- the course's formula, which is right.
[Vm, Dm] = eig(Kn, Mn);
w = sqrt(diag(Dm));
a = kc*lc + gc*(mp + Mc);
whand = sqrt((a + [-1; 1]*sqrt(a^2 - 4*gc*kc*lc*Mc))/(2*lc*Mc));
assert(max(abs(w - whand)) < 1e-12, 'eig(K, M) vs the hand formula');
fprintf('natural frequencies: %.4f, %.4f rad/s  (%.4f, %.4f Hz)\n', w, w/(2*pi));
% Mode shapes from the first row of (K - w^2 M) v = 0:
%     th/x = (k - (M+m) w^2)/(m l w^2).
ratio = Vm(2, :)./Vm(1, :);
assert(max(abs(ratio' - (kc - (Mc + mp)*w.^2)./(mp*lc*w.^2))) < 1e-9, 'mode shapes');
fprintf('mode shapes th/x: %.4f rad/m (slow: cart and bob together), %.4f rad/m (fast: against each other)\n', ratio);

% The course's matrices: M_matrix = [M+m  m*l; m  m*l], K_matrix = [k 0; 0 m*g]
% -- the theta row divided by l, so M is not symmetric. Dividing a row of
% both K and M by l leaves det(K - w^2 M) = 0 unchanged, so the frequencies
% and mode shapes survive; the FRF's second column does not (below).
Mseed = [Mc + mp, mp*lc; mp, mp*lc];
Kseed = [kc 0; 0 mp*gc];
assert(~issymmetric(Mseed), 'the course M is not symmetric');
[~, Dseed] = eig(Kseed, Mseed);
assert(max(abs(sort(sqrt(real(diag(Dseed)))) - w)) < 1e-9, 'same frequencies from the course matrices');

%% Nonlinear free response for the course's six initial conditions
% State z = [x; th; x'; th']. Solving Newton's two equations for x'' and
% th'' (multiply the second by cos th and subtract):
%     x''  = (m l th'^2 sin th + m g sin th cos th - k x - C x')/(M + m sin^2 th)
%     th'' = (-m l th'^2 sin th cos th - (m + M) g sin th + (k x + C x') cos th)/(l (M + m sin^2 th))
% The course's code has (m*M)*g for (m+M)*g, and replaces sin th by th and
% cos th by 1 while keeping m th^2 in the denominator: neither the
% nonlinear model nor the linear one. cartpend (below) is the full model.
% First, check it against Lagrange's equations, solved by odeToVectorField
% (whose state is [th; th'; x; x']), at a few random states.
[Vf, S] = odeToVectorField(eqs);
rhsL = matlabFunction(subs(Vf, pars, vals), 'vars', {'t', 'Y'});
rng(1);
for trial = 1:5
  z = randn(4, 1);
  dz = cartpend(0, z, Mc, mp, kc, Cc, gc, lc);
  dY = rhsL(0, [z(2); z(4); z(1); z(3)]);
  assert(norm(dz - [dY(3); dY(1); dY(4); dY(2)]) < 1e-10, 'hand RHS vs Lagrange RHS');
end

ics = [0 0 0 0; 0.1 0 0 0; 0 0.1 0 0; 0 0 0.1 0; 0 0 0 0.1; 0.1 0.1 0.1 0.1];
titles = {'x = \theta = \dot{x} = \dot{\theta} = 0', 'x = 0.1', '\theta = 0.1', ...
          '\dot{x} = 0.1', '\dot{\theta} = 0.1', 'all four = 0.1'};
energy = @(z) Mc*z(:,3).^2/2 + mp*((z(:,3) + lc*z(:,4).*cos(z(:,2))).^2 + (lc*z(:,4).*sin(z(:,2))).^2)/2 ...
              + kc*z(:,1).^2/2 + mp*gc*lc*(1 - cos(z(:,2)));
% The linear model's exact solution, for comparison: z(t) = W e^(L t) W^(-1) z0.
A = [zeros(2), eye(2); -Mn\Kn, -Mn\Cn];
[W, L] = eig(A);
lam = diag(L);
opts = odeset('RelTol', 1e-8, 'AbsTol', 1e-10);
tspan = 0:0.02:10;
dev = zeros(1, 6);
figure
for j = 1:6
  [tn, z] = ode45(@(t, z) cartpend(t, z, Mc, mp, kc, Cc, gc, lc), tspan, ics(j, :)', opts);
  E = energy(z);
  % dE/dt = -C x'^2 <= 0: the damper on the cart only takes energy out.
  assert(all(diff(E) < 1e-7), 'energy must not increase');
  zlin = real(W*(exp(lam*tn').*(W\ics(j, :)')));
  dev(j) = max(max(abs(z(:, 1:2)' - zlin(1:2, :))));
  subplot(2, 3, j)
  plot(tn, z(:, 1), 'b-', tn, z(:, 2), 'r-')
  grid on
  xlabel('Time t (s)')
  ylabel('x (m), \theta (rad)')
  title(titles{j})
  legend('cart x', 'pendulum \theta')
end
% Started at rest in equilibrium nothing moves; from 0.1 the nonlinear
% and linear models agree to a few percent of the amplitude.
assert(dev(1) == 0, 'equilibrium stays put');
assert(all(dev(2:end) < 0.01), 'small motions follow the linear model');
fprintf('largest nonlinear - linear difference, six starts: %s\n', sprintf('%.1e ', dev));

%% Frequency response functions
% H(w) = (K - w^2 M + i w C)^(-1). H(1,1) is cart displacement per newton
% on the cart, H(2,2) the angle per newton-metre on the pendulum. The
% course plots these against w in rad/s and labels the axis Hz.
wf = linspace(0, 8, 1601);
H = frf(Mn, Cn, Kn, wf);
% The course's own loop, with inv, gives the same array:
Hloop = zeros(2, 2, numel(wf));
for n = 1:numel(wf)
  Hloop(:, :, n) = inv(-wf(n)^2*Mn + Cn*1i*wf(n) + Kn);
end
assert(max(abs(H(:) - Hloop(:))) < 1e-12, 'frf vs the loop');
% Symmetric M, C, K give a symmetric H (Maxwell's reciprocity): H12 = H21.
assert(max(abs(squeeze(H(1, 2, :) - H(2, 1, :)))) < 1e-12, 'reciprocity');
% With the course's row-scaled matrices, A_seed = diag(1, 1/l) A, so
% inv(A_seed) = inv(A) diag(1, l): its second column is l times ours, and
% reciprocity is lost.
Hseed = frf(Mseed, diag([Cc 0]), Kseed, wf);
d1 = Hseed(:, 1, :) - H(:, 1, :);
d2 = Hseed(:, 2, :) - lc*H(:, 2, :);
assert(max(abs(d1(:))) < 1e-12 && max(abs(d2(:))) < 1e-12, 'course FRF = ours with column 2 scaled by l');
H11 = abs(squeeze(H(1, 1, :)))';
pk = wf(find(H11(2:end-1) > H11(1:end-2) & H11(2:end-1) > H11(3:end)) + 1);
assert(numel(pk) == 2 && max(abs(pk - w')) < 0.02, 'two peaks near the natural frequencies');
fprintf('|H11| peaks at %.3f and %.3f rad/s\n', pk);

figure
units = {'m/N', 'm/(N m)'; 'rad/N', 'rad/(N m)'};
for i = 1:2
  for j = 1:2
    subplot(2, 2, 2*(i-1) + j)
    semilogy(wf, abs(squeeze(H(i, j, :))), 'b-', 'LineWidth', 1.2)
    grid on
    xlabel('Frequency \omega (rad/s)')
    ylabel(['Magnitude (' units{i, j} ')'])
    title(sprintf('|H_{%d%d}|', i, j))
  end
end

%% Key results
fprintf('\nM = [%g %g; %g %g] (symmetric), K = diag(%g, %g)\n', Mn', diag(Kn));
fprintf('natural frequencies %.4f and %.4f rad/s; FRF peaks %.3f and %.3f rad/s\n', w, pk);

function dz = cartpend(~, z, M, m, k, C, g, l)
  % Full nonlinear cart-pendulum: z = [x; th; x'; th'].
  s = sin(z(2)); c = cos(z(2));
  den = M + m*s^2;
  dz = zeros(4, 1);
  dz(1) = z(3);
  dz(2) = z(4);
  dz(3) = (m*l*z(4)^2*s + m*g*s*c - k*z(1) - C*z(3))/den;
  dz(4) = (-m*l*z(4)^2*s*c - (m + M)*g*s + (k*z(1) + C*z(3))*c)/(l*den);
end
