fn main() {
    let src = std::env::args().nth(1).unwrap();
    match odelab::syntax::parse_program(&src) {
        Ok(p) => {
            for s in &p.body {
                println!("{:?}", s.node);
            }
            for f in &p.functions {
                println!("FN {:?}", f.name.node);
            }
        }
        Err(e) => println!("ERR {} at {:?}", e.message, e.span),
    }
}
