local t = {}
for y = 0, 999 do for x = 0, 999 do t[y * 1000 + x] = 4 end end
print(#t)
