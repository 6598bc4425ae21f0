#pragma mssp state
struct S {
  double x = 0;
};

#pragma mssp program
void run(S& s) {
#pragma mssp block first speculate(x: linear)
  { s.x = s.x + 1; }
}

int main() {
  S s;
  run(s);
}

// CHECK: {{.*}}unknown_predictor.cpp:8:39: error: unknown predictor 'linear'; the predictors are last, stride, fcm and dfcm
