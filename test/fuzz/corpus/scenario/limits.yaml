name: "a b"
seed: -1
laughs: &l [*l]
dup: 1
dup: 2
deep: [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[1]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]
---
second: document
