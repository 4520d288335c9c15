%% Free vibration of a spring-mass system, by Euler's method
% The course's first example: m x'' + k x = 0 with m = 10 kg, k = 160 N/m,
% x(0) = 0 and x'(0) = 6 m/s. By hand (characteristic roots +-4i and the
% two initial conditions) the exact solution is x(t) = 3/2 sin(4t).
m = 10;
k = 160;
wn = sqrt(k/m)

%% Euler's method on the first-order system
% x' = v, v' = -(k/m) x. Euler's method is first order, so halving h
% roughly halves the error at t = 1.
errors = [];
for h = [0.01 0.005 0.0025]
  x = 0; v = 6;
  for n = 1:round(1/h)
    a = -(k/m)*x;
    x = x + h*v;
    v = v + h*a;
  end
  errors(end+1) = abs(x - 1.5*sin(4));
end
errors
ratios = errors(1:end-1) ./ errors(2:end)
assert(all(abs(ratios - 2) < 0.1), 'Euler should be first order')

%% Semi-implicit Euler keeps the energy bounded
% Updating v first and then x with the new v is symplectic: the energy
% E = (m v^2 + k x^2)/2 stays near its initial value 180 J.
h = 0.01; x = 0; v = 6;
E = zeros(1, 1000);
for n = 1:1000
  v = v - h*(k/m)*x;
  x = x + h*v;
  E(n) = (m*v^2 + k*x^2)/2;
end
energy_range = [min(E) max(E)]
assert(max(abs(E - 180)) < 0.05*180, 'energy should stay within 5%')
fprintf('x(10) = %.4f (exact %.4f)\n', x, 1.5*sin(40))
