% s = mat2json(M): M as a JSON list of rows. Octave's jsonencode flattens a
% column vector, which the state-space JSON cannot take.
function s = mat2json(M)
  rows = cell(1, rows(M));
  for i = 1:numel(rows)
    rows{i} = ["[" strjoin(arrayfun(@(x) sprintf("%.17g", x), M(i, :), "UniformOutput", false), ",") "]"];
  end
  s = ["[" strjoin(rows, ",") "]"];
end
