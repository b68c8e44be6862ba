% write_model(path, name, A, B, C, D, delay_s): a state-space JSON model file
% as DESIGN.md defines it, every number to 17 significant digits.
function write_model(path, name, A, B, C, D, delay)
  fid = fopen(path, "w");
  fprintf(fid, "{\"name\": \"%s\", \"sign\": \"pilot\", \"A\": %s, \"B\": %s, \"C\": %s, \"D\": %s, \"delay_s\": %.17g}", ...
          name, mat2json(A), mat2json(B), mat2json(C), mat2json(D), delay);
  fclose(fid);
end
