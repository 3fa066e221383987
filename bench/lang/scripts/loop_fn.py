def run():
    s = 0
    for i in range(10000000):
        s += i * 2 % 7
    return s
print(run())
